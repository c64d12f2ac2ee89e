// Only in the libFuzzer executables: tinygltf and stb_image compiled from their headers, so that
// the fuzzer sees coverage inside them and ASan checks their memory accesses. The system's
// libtinygltf.so and libstb.so are not instrumented: bugs in them would show up only as a stray
// SEGV, and the fuzzer would be blind to their branches. Definitions in the executable take
// precedence over the shared libraries' at link time.
#define TINYGLTF_IMPLEMENTATION
#define STB_IMAGE_IMPLEMENTATION
#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <tiny_gltf.h>
// The same for tinyobjloader (libtinyobjloader.so), which parses the OBJ target's input.
#define TINYOBJLOADER_IMPLEMENTATION
#include <tiny_obj_loader.h>
