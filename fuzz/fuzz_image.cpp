// PNG/JPEG decoding (image/io.h) on arbitrary bytes.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "depict/core/error.h"
#include "depict/image/io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    try {
        auto img = depict::image::decode_image(
            std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.png");
        if (img.width() > 0 && img.width() * img.height() < 4096) depict::image::encode_png(img);
    } catch (const depict::Error&) {
    }
    return 0;
}
