#include "depict/image/filter.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "depict/core/error.h"
#include "depict/core/parallel.h"

namespace depict::image {
namespace {

// One tap list per output sample: a separable pass is out[i] = Σ w_k in[first + k].
struct Taps {
    int first = 0;
    std::vector<float> w;
};

// Horizontal pass of `taps` over every row, then the same code on the transposed problem.
Image pass_x(const Image& in, int out_w, const std::vector<Taps>& taps) {
    Image out(out_w, in.height());
    parallel_for(0, static_cast<std::size_t>(in.height()), [&](std::size_t yy) {
        int y = static_cast<int>(yy);
        for (int x = 0; x < out_w; ++x) {
            const Taps& t = taps[static_cast<std::size_t>(x)];
            glm::vec4 acc(0.0f);
            for (std::size_t k = 0; k < t.w.size(); ++k)
                acc += t.w[k] * in.clamped(t.first + static_cast<int>(k), y);
            out.at(x, y) = acc;
        }
    });
    return out;
}
Image pass_y(const Image& in, int out_h, const std::vector<Taps>& taps) {
    Image out(in.width(), out_h);
    parallel_for(0, static_cast<std::size_t>(out_h), [&](std::size_t yy) {
        int y = static_cast<int>(yy);
        const Taps& t = taps[yy];
        for (int x = 0; x < in.width(); ++x) {
            glm::vec4 acc(0.0f);
            for (std::size_t k = 0; k < t.w.size(); ++k)
                acc += t.w[k] * in.clamped(x, t.first + static_cast<int>(k));
            out.at(x, y) = acc;
        }
    });
    return out;
}

std::vector<Taps> convolution_taps(int n, const std::vector<float>& kernel) {
    int r = static_cast<int>(kernel.size() / 2);
    std::vector<Taps> taps(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) taps[static_cast<std::size_t>(i)] = {i - r, kernel};
    return taps;
}

Image separable(const Image& img, const std::vector<float>& kernel) {
    if (img.empty()) return img;
    Image tmp = pass_x(img, img.width(), convolution_taps(img.width(), kernel));
    return pass_y(tmp, img.height(), convolution_taps(img.height(), kernel));
}

float sinc(float x) {
    if (std::abs(x) < 1e-6f) return 1.0f;
    float px = std::numbers::pi_v<float> * x;
    return std::sin(px) / px;
}

float kernel_value(ResampleFilter f, float x) {
    x = std::abs(x);
    switch (f) {
        case ResampleFilter::Box:
            return x < 0.5f ? 1.0f : 0.0f;
        case ResampleFilter::Triangle:
            return std::max(0.0f, 1.0f - x);
        case ResampleFilter::Lanczos3:
            return x < 3.0f ? sinc(x) * sinc(x / 3.0f) : 0.0f;
        case ResampleFilter::Nearest:
            return 0.0f;
    }
    return 0.0f;
}
float kernel_support(ResampleFilter f) {
    switch (f) {
        case ResampleFilter::Box:
            return 0.5f;
        case ResampleFilter::Triangle:
            return 1.0f;
        case ResampleFilter::Lanczos3:
            return 3.0f;
        case ResampleFilter::Nearest:
            return 0.5f;
    }
    return 1.0f;
}

std::vector<Taps> resample_taps(int in_n, int out_n, ResampleFilter f) {
    std::vector<Taps> taps(static_cast<std::size_t>(out_n));
    const float scale = static_cast<float>(in_n) / static_cast<float>(out_n);
    const float widen = std::max(1.0f, scale);
    const float support = kernel_support(f) * widen;
    for (int i = 0; i < out_n; ++i) {
        float center = (static_cast<float>(i) + 0.5f) * scale;  // in input pixel units
        Taps& t = taps[static_cast<std::size_t>(i)];
        if (f == ResampleFilter::Nearest) {
            t.first = std::min(in_n - 1, static_cast<int>(std::floor(center)));
            t.w = {1.0f};
            continue;
        }
        int lo = static_cast<int>(std::floor(center - support));
        int hi = static_cast<int>(std::ceil(center + support));
        t.first = lo;
        float sum = 0.0f;
        for (int j = lo; j <= hi; ++j) {
            float w = kernel_value(f, (static_cast<float>(j) + 0.5f - center) / widen);
            t.w.push_back(w);
            sum += w;
        }
        if (sum == 0.0f) {  // a box narrower than the sample spacing: take the nearest pixel
            t.first = std::clamp(static_cast<int>(std::floor(center)), 0, in_n - 1);
            t.w = {1.0f};
        } else {
            for (float& w : t.w) w /= sum;
        }
    }
    return taps;
}

}  // namespace

Image box_blur(const Image& img, int radius) {
    if (radius < 0) throw InputError("box blur radius must be >= 0, got " + std::to_string(radius));
    if (radius == 0) return img;
    std::vector<float> k(static_cast<std::size_t>(2 * radius + 1), 1.0f / (2 * radius + 1));
    return separable(img, k);
}

Image gaussian_blur(const Image& img, float sigma) {
    if (!(sigma >= 0.0f) || !std::isfinite(sigma))
        throw InputError("gaussian sigma must be a finite number >= 0");
    if (sigma < 1e-3f) return img;
    int r = static_cast<int>(std::ceil(3.0f * sigma));
    std::vector<float> k(static_cast<std::size_t>(2 * r + 1));
    float sum = 0.0f;
    for (int i = -r; i <= r; ++i) {
        float w = std::exp(-0.5f * static_cast<float>(i * i) / (sigma * sigma));
        k[static_cast<std::size_t>(i + r)] = w;
        sum += w;
    }
    for (float& w : k) w /= sum;
    return separable(img, k);
}

Image resize(const Image& img, int width, int height, ResampleFilter filter) {
    if (width <= 0 || height <= 0 || width > kMaxResize || height > kMaxResize)
        throw InputError("resize: size must be between 1 and " + std::to_string(kMaxResize) +
                         ", got " + std::to_string(width) + "x" + std::to_string(height));
    if (img.empty()) throw InputError("resize: empty image");
    if (width == img.width() && height == img.height()) return img;
    Image tmp = pass_x(img, width, resample_taps(img.width(), width, filter));
    return pass_y(tmp, height, resample_taps(img.height(), height, filter));
}

}  // namespace depict::image
