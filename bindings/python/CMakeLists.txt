# The Python module sandwater._core (pybind11), written over the public C API only.
# Under scikit-build-core (pip install .) the module and the sandwater library go into the wheel's
# sandwater/ folder, the module finding the library through RPATH $ORIGIN. In a plain build tree
# (-DSANDWATER_BUILD_PYTHON=ON) the package is staged at <build>/bindings/python/sandwater, so
# PYTHONPATH=<build>/bindings/python imports it.
find_package(Python 3.8 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG REQUIRED)

pybind11_add_module(_core MODULE src/module.cpp)
target_link_libraries(_core PRIVATE sandwater::sandwater)
target_compile_features(_core PRIVATE cxx_std_17)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(_core PRIVATE -Wall -Wextra)
endif()

set(staging "${CMAKE_CURRENT_BINARY_DIR}/sandwater")
if(APPLE)
  set(origin "@loader_path")
else()
  set(origin "$ORIGIN")
endif()
set_target_properties(_core PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY "${staging}$<0:>"  # $<0:> keeps multi-config generators from adding a subfolder
  INSTALL_RPATH "${origin}")
foreach(file __init__.py __init__.pyi _png.py py.typed)
  configure_file(sandwater/${file} "${staging}/${file}" COPYONLY)
endforeach()

if(SKBUILD)
  install(TARGETS _core LIBRARY DESTINATION ${SKBUILD_PROJECT_NAME})
  # The library goes in once, under its SONAME (what _core records as needed); a wheel cannot hold
  # the usual symlinks and would carry each as a full copy.
  if(WIN32)
    install(TARGETS sandwater RUNTIME DESTINATION ${SKBUILD_PROJECT_NAME})
  else()
    install(FILES "$<TARGET_FILE:sandwater>" DESTINATION ${SKBUILD_PROJECT_NAME}
            RENAME "$<TARGET_SONAME_FILE_NAME:sandwater>")
  endif()
endif()
