// depict benchmarks: `make bench`. Prints the GL renderer so figures name the machine.
#include <benchmark/benchmark.h>

#include <cstdio>

#include "depict/gl/context.h"

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    try {
        auto& ctx = depict::gl::headless_context();
        benchmark::AddCustomContext("gl_renderer", ctx.renderer());
        benchmark::AddCustomContext("gl_version", ctx.version());
    } catch (const std::exception& e) {
        std::fprintf(stderr, "no GL context: %s\n", e.what());
    }
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
