// Mesh files (mesh/io.h) of every format the reader takes, on arbitrary bytes: the first byte
// picks the extension (so the importer that format goes to), the rest is the file. Every input
// ends in a valid mesh or a depict::Error — never a crash, a hang (the reader runs in a child
// process under a 2 s limit) or another exception.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>

#include "depict/core/error.h"
#include "depict/mesh/io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace depict;
    if (size < 1) return 0;
    static const char* const kExt[] = {".obj", ".ply", ".stl", ".off", ".gltf", ".glb",
                                       ".fbx", ".dae", ".3ds", ".js",   ".json"};
    const std::string ext = kExt[data[0] % (sizeof kExt / sizeof kExt[0])];
    std::string path = "/tmp/depict-fuzz-mesh-XXXXXX" + ext;
    const int fd = ::mkstemps(path.data(), static_cast<int>(ext.size()));
    if (fd < 0) return 0;
    const std::size_t n = size - 1;
    bool written = ::write(fd, data + 1, n) == static_cast<ssize_t>(n);
    ::close(fd);
    if (written) {
        try {
            mesh::MeshLimits limits;
            limits.seconds_per_100mb = 2.0;
            limits.max_triangles = 2'000'000;
            const mesh::TriangleMesh m = mesh::load_mesh(path, limits);
            mesh::validate(m, path);
        } catch (const depict::Error&) {
        }
    }
    ::unlink(path.c_str());
    return 0;
}
