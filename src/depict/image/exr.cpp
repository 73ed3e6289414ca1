#include "depict/image/exr.h"

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfIO.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>
#include <ImfStandardAttributes.h>
#include <ImfStringAttribute.h>
#include <ImfThreading.h>

#include <algorithm>
#include <cstring>
#include <set>
#include <thread>

#include "depict/core/error.h"
#include "depict/core/file.h"
#include "depict/core/parallel.h"

namespace depict::image {
namespace {

// The file in memory, written out at once (atomically) when complete.
class MemoryOut : public Imf::OStream {
  public:
    MemoryOut() : Imf::OStream("memory") {}
    void write(const char c[], int n) override {
        const std::size_t end = pos_ + static_cast<std::size_t>(n);
        if (end > bytes_.size()) {
            if (end > bytes_.capacity()) bytes_.reserve(std::max(end, 2 * bytes_.capacity()));
            bytes_.resize(end);
        }
        std::memcpy(bytes_.data() + pos_, c, static_cast<std::size_t>(n));
        pos_ = end;
    }
    uint64_t tellp() override { return pos_; }
    void seekp(uint64_t pos) override { pos_ = static_cast<std::size_t>(pos); }
    std::string& bytes() { return bytes_; }

  private:
    std::string bytes_;
    std::size_t pos_ = 0;
};

}  // namespace

std::string encode_exr(const std::vector<ExrLayer>& layers,
                       const std::map<std::string, std::string>& extra) {
    if (layers.empty() || !layers.front().image || layers.front().image->empty())
        throw InputError("an EXR file needs at least one layer");
    const int w = layers.front().image->width(), h = layers.front().image->height();
    Imf::Header header(w, h);
    // ZIP (lossless, what every reader takes) at zlib's fastest level: a third of the time of
    // the default level for files a tenth larger.
    header.compression() = Imf::ZIP_COMPRESSION;
    header.zipCompressionLevel() = 1;
    Imf::addChromaticities(header, Imf::Chromaticities());  // Rec. 709 primaries, D65
    for (const auto& [key, value] : extra) header.insert(key, Imf::StringAttribute(value));

    // The channels as planes (EXR slices must have the file's type): half floats converted on
    // every core into one buffer kept between calls (a frame after another: no new pages).
    struct Plane {
        const Image* image;
        int c;
        bool full;
        std::size_t offset;  // bytes into the buffer
    };
    std::set<std::string> names;
    std::vector<Plane> planes;
    std::vector<std::string> plane_names;
    const std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
    std::size_t bytes = 0;
    for (const ExrLayer& l : layers) {
        if (!l.image || l.image->width() != w || l.image->height() != h)
            throw InputError("EXR layer '" + l.name + "' is not the size of the others");
        if (l.channels.size() > 4)
            throw InputError("EXR layer '" + l.name + "': at most 4 channels");
        for (std::size_t c = 0; c < l.channels.size(); ++c) {
            const std::string name = l.name.empty() ? l.channels[c] : l.name + "." + l.channels[c];
            if (!names.insert(name).second) throw InputError("EXR channel '" + name + "' twice");
            planes.push_back({l.image, static_cast<int>(c), l.full_float, bytes});
            plane_names.push_back(name);
            bytes += n * (l.full_float ? sizeof(float) : sizeof(half));
            bytes = (bytes + 15) & ~std::size_t{15};
        }
    }
    thread_local std::vector<char> kept;
    if (kept.size() < bytes) kept.resize(bytes);
    char* const buffer = kept.data();  // this thread's (the workers below have their own)
    parallel_for(
        0, static_cast<std::size_t>(h),
        [&](std::size_t y) {
            const std::size_t from = y * static_cast<std::size_t>(w),
                              to = from + static_cast<std::size_t>(w);
            for (const Plane& p : planes) {
                const glm::vec4* px = p.image->data();
                if (p.full) {
                    auto* dst = reinterpret_cast<float*>(buffer + p.offset);
                    for (std::size_t i = from; i < to; ++i) dst[i] = px[i][p.c];
                } else {
                    auto* dst = reinterpret_cast<half*>(buffer + p.offset);
                    for (std::size_t i = from; i < to; ++i) dst[i] = half(px[i][p.c]);
                }
            }
        },
        16);
    Imf::FrameBuffer fb;
    for (std::size_t k = 0; k < planes.size(); ++k) {
        const Plane& p = planes[k];
        const Imf::PixelType type = p.full ? Imf::FLOAT : Imf::HALF;
        const std::size_t size = p.full ? sizeof(float) : sizeof(half);
        header.channels().insert(plane_names[k], Imf::Channel(type));
        fb.insert(plane_names[k],
                  Imf::Slice(type, buffer + p.offset, size, size * static_cast<std::size_t>(w)));
    }
    MemoryOut out;
    try {
        // Blocks compressed on every core: each block alone, written in order, so the bytes do
        // not depend on the threads.
        static const int threads = [] {
            const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
            Imf::setGlobalThreadCount(cores);
            return cores;
        }();
        Imf::OutputFile file(out, header, threads);
        file.setFrameBuffer(fb);
        file.writePixels(h);
    } catch (const std::exception& e) {
        throw IoError(std::string("EXR encoding: ") + e.what());
    }
    return std::move(out.bytes());
}

void write_exr(const std::filesystem::path& path, const std::vector<ExrLayer>& layers,
               const std::map<std::string, std::string>& extra) {
    write_file_atomic(path, encode_exr(layers, extra));
}

ExrChannels read_exr(const std::filesystem::path& path) {
    ExrChannels r;
    try {
        Imf::InputFile file(path.c_str(), 1);
        const Imath::Box2i dw = file.header().dataWindow();
        r.width = dw.max.x - dw.min.x + 1;
        r.height = dw.max.y - dw.min.y + 1;
        const std::size_t n =
            static_cast<std::size_t>(r.width) * static_cast<std::size_t>(r.height);
        Imf::FrameBuffer fb;
        for (auto it = file.header().channels().begin(); it != file.header().channels().end();
             ++it) {
            std::vector<float>& v = r.channels[it.name()];
            v.assign(n, 0.0f);
            char* base = reinterpret_cast<char*>(v.data()) -
                         (static_cast<std::ptrdiff_t>(dw.min.x) +
                          static_cast<std::ptrdiff_t>(dw.min.y) * r.width) *
                             static_cast<std::ptrdiff_t>(sizeof(float));
            fb.insert(it.name(), Imf::Slice(Imf::FLOAT, base, sizeof(float),
                                            sizeof(float) * static_cast<std::size_t>(r.width)));
        }
        for (auto it = file.header().begin(); it != file.header().end(); ++it)
            if (const auto* s = dynamic_cast<const Imf::StringAttribute*>(&it.attribute()))
                r.attributes[it.name()] = s->value();
        file.setFrameBuffer(fb);
        file.readPixels(dw.min.y, dw.max.y);
    } catch (const std::exception& e) {
        throw InputError(path.string(), 0, std::string("not a readable EXR file: ") + e.what());
    }
    return r;
}

}  // namespace depict::image
