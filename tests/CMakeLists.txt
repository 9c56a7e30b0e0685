# Each folder holds one kind of test: C API conformance (in C and C++), physics (GoogleTest).
add_subdirectory(capi)
add_subdirectory(physics)
