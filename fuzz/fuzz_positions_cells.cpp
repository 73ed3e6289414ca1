// The npm bunny's positions/cells format (mesh/io.h) on arbitrary text.
#include <cstddef>
#include <cstdint>
#include <string>

#include "depict/core/error.h"
#include "depict/mesh/io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    try {
        depict::mesh::parse_positions_cells(std::string(reinterpret_cast<const char*>(data), size),
                                            "fuzz.js");
    } catch (const depict::Error&) {
    }
    return 0;
}
