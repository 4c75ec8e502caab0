// tinyobjloader's parser compiled into the fuzz build (instead of Debian's
// shared library), so the fuzzer instruments it and ASan checks it.
#define TINYOBJLOADER_IMPLEMENTATION
#include <tiny_obj_loader.h>
