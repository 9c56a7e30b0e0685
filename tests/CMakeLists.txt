# Each folder holds one kind of test: C API conformance (in C and C++), physics (GoogleTest),
# and installing for a find_package consumer.
add_subdirectory(capi)
add_subdirectory(physics)
add_subdirectory(install)
