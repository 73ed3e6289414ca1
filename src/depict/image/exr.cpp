#include "depict/image/exr.h"

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfIO.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>
#include <ImfStandardAttributes.h>
#include <ImfStringAttribute.h>

#include <cstring>
#include <set>

#include "depict/core/error.h"
#include "depict/core/file.h"

namespace depict::image {
namespace {

// The file in memory, written out at once (atomically) when complete.
class MemoryOut : public Imf::OStream {
  public:
    MemoryOut() : Imf::OStream("memory") {}
    void write(const char c[], int n) override {
        const std::size_t end = pos_ + static_cast<std::size_t>(n);
        if (end > bytes_.size()) bytes_.resize(end);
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
    header.compression() = Imf::ZIP_COMPRESSION;
    Imf::addChromaticities(header, Imf::Chromaticities());  // Rec. 709 primaries, D65
    for (const auto& [key, value] : extra) header.insert(key, Imf::StringAttribute(value));

    // The channels as planes (EXR stores each channel apart), half or float.
    std::set<std::string> names;
    std::vector<std::vector<half>> halves;
    std::vector<std::vector<float>> floats;
    struct Plane {
        std::string name;
        bool full;
        std::size_t index;
    };
    std::vector<Plane> planes;
    const std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
    for (const ExrLayer& l : layers) {
        if (!l.image || l.image->width() != w || l.image->height() != h)
            throw InputError("EXR layer '" + l.name + "' is not the size of the others");
        if (l.channels.size() > 4)
            throw InputError("EXR layer '" + l.name + "': at most 4 channels");
        for (std::size_t c = 0; c < l.channels.size(); ++c) {
            const std::string name = l.name.empty() ? l.channels[c] : l.name + "." + l.channels[c];
            if (!names.insert(name).second) throw InputError("EXR channel '" + name + "' twice");
            const glm::vec4* px = l.image->data();
            if (l.full_float) {
                std::vector<float> v(n);
                for (std::size_t i = 0; i < n; ++i) v[i] = px[i][static_cast<int>(c)];
                planes.push_back({name, true, floats.size()});
                floats.push_back(std::move(v));
            } else {
                std::vector<half> v(n);
                for (std::size_t i = 0; i < n; ++i) v[i] = half(px[i][static_cast<int>(c)]);
                planes.push_back({name, false, halves.size()});
                halves.push_back(std::move(v));
            }
        }
    }
    Imf::FrameBuffer fb;
    for (const Plane& p : planes) {
        header.channels().insert(p.name, Imf::Channel(p.full ? Imf::FLOAT : Imf::HALF));
        char* base = p.full ? reinterpret_cast<char*>(floats[p.index].data())
                            : reinterpret_cast<char*>(halves[p.index].data());
        const std::size_t size = p.full ? sizeof(float) : sizeof(half);
        fb.insert(p.name, Imf::Slice(p.full ? Imf::FLOAT : Imf::HALF, base, size,
                                     size * static_cast<std::size_t>(w)));
    }
    MemoryOut out;
    try {
        Imf::OutputFile file(out, header, 1);  // one thread: the same bytes every time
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
