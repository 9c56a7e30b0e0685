// The C conformance test compiled as C++: the header must be valid, warning-free C++ too.
#include "conformance.c"
