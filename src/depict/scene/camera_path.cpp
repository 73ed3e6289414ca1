#include "depict/scene/camera_path.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <nlohmann/json.hpp>
#include <sstream>

#include "depict/core/error.h"
#include "depict/core/file.h"

namespace depict::scene {
float parse_number(const std::string& token, const std::string& context) {
    try {
        std::size_t used = 0;
        const float v = std::stof(token, &used);
        if (used != token.size() || !std::isfinite(v)) throw std::invalid_argument(token);
        return v;
    } catch (const std::exception&) {
        throw InputError(context + ": '" + token + "' is not a number");
    }
}

namespace {

std::vector<float> parse_numbers(const std::string& args, const std::string& part) {
    std::vector<float> out;
    std::stringstream ss(args);
    std::string tok;
    while (std::getline(ss, tok, ','))
        out.push_back(parse_number(tok, "camera path '" + part + "'"));
    return out;
}

std::vector<CameraKey> load_keys(const std::string& file) {
    std::string text = read_file(file);
    nlohmann::json j;
    try {
        j = nlohmann::json::parse(text);
    } catch (const nlohmann::json::exception& e) {
        throw InputError(file, 0, std::string("malformed JSON: ") + e.what());
    }
    if (!j.is_array() || j.size() < 2)
        throw InputError(file, 0, "keyframes must be a JSON array of at least 2 keys");
    std::vector<CameraKey> keys;
    auto vec = [&](const nlohmann::json& v, const std::string& path) {
        if (!v.is_array() || v.size() != 3 || !v[0].is_number() || !v[1].is_number() ||
            !v[2].is_number())
            throw InputError(file, 0, path + ": must be [x, y, z]");
        glm::vec3 out(v[0].get<float>(), v[1].get<float>(), v[2].get<float>());
        if (!std::isfinite(out.x) || !std::isfinite(out.y) || !std::isfinite(out.z))
            throw InputError(file, 0, path + ": must be finite");
        return out;
    };
    auto number = [&](const nlohmann::json& k, const char* key, float def,
                      const std::string& path) {
        if (!k.contains(key)) return def;
        const auto& v = k[key];
        if (!v.is_number() || !std::isfinite(v.get<double>()))
            throw InputError(file, 0, path + "." + key + ": must be a number");
        return v.get<float>();
    };
    for (std::size_t i = 0; i < j.size(); ++i) {
        const auto& k = j[i];
        std::string p = "[" + std::to_string(i) + "]";
        if (!k.is_object() || !k.contains("eye") || !k.contains("target"))
            throw InputError(file, 0, p + ": a key needs \"eye\" and \"target\"");
        CameraKey key;
        key.t = number(k, "t", keys.empty() ? 0.0f : 1.0f, p);
        key.eye = vec(k["eye"], p + ".eye");
        key.target = vec(k["target"], p + ".target");
        key.fov_y_deg = number(k, "fov", 35.0f, p);
        key.roll_deg = number(k, "roll", 0.0f, p);
        if (!(key.fov_y_deg > 0.0f && key.fov_y_deg < 179.0f))
            throw InputError(file, 0, p + ".fov: must be in (0, 179)");
        if (!keys.empty() && !(key.t > keys.back().t))
            throw InputError(file, 0, p + ".t: key times must increase");
        keys.push_back(key);
    }
    return keys;
}

}  // namespace

CameraPath CameraPath::parse(const std::string& spec) {
    CameraPath path;
    if (spec.empty() || spec == "none" || spec == "static") return path;
    std::stringstream ss(spec);
    std::string part;
    while (std::getline(ss, part, '+')) {
        auto colon = part.find(':');
        std::string kind = part.substr(0, colon);
        std::string args = colon == std::string::npos ? "" : part.substr(colon + 1);
        CameraMove m;
        if (kind == "keyframes") {
            if (args.empty())
                throw InputError("camera path 'keyframes' needs a file: keyframes:FILE.json");
            m.kind = CameraMove::Kind::Keyframes;
            m.keys = load_keys(args);
            path.moves_.push_back(m);
            continue;
        }
        std::vector<float> v = args.empty() ? std::vector<float>{} : parse_numbers(args, part);
        auto need = [&](std::size_t lo, std::size_t hi) {
            if (v.size() < lo || v.size() > hi)
                throw InputError("camera path '" + part + "': expected " + std::to_string(lo) +
                                 (hi > lo ? "-" + std::to_string(hi) : "") + " numbers");
        };
        if (kind == "orbit") {
            need(1, 2);
            m.kind = CameraMove::Kind::Orbit;
        } else if (kind == "pan") {
            need(2, 2);
            m.kind = CameraMove::Kind::Pan;
        } else if (kind == "zoom" || kind == "dolly") {
            need(1, 1);
            if (!(v[0] > 0.0f)) throw InputError("camera path '" + part + "': factor must be > 0");
            m.kind = kind == "zoom" ? CameraMove::Kind::Zoom : CameraMove::Kind::Dolly;
        } else if (kind == "roll") {
            need(1, 1);
            m.kind = CameraMove::Kind::Roll;
        } else {
            throw InputError("unknown camera path move '" + kind +
                             "' (valid: orbit, pan, zoom, dolly, roll, keyframes)");
        }
        m.a = v.empty() ? 0.0f : v[0];
        m.b = v.size() > 1 ? v[1] : 0.0f;
        path.moves_.push_back(m);
    }
    return path;
}

Camera CameraPath::at(const Camera& base, float t, float radius) const {
    Camera cam = base;
    t = std::clamp(t, 0.0f, 1.0f);
    for (const auto& m : moves_) {
        switch (m.kind) {
            case CameraMove::Kind::Orbit: {
                glm::vec3 up = glm::normalize(cam.up);
                glm::vec3 offset = cam.eye - cam.target;
                glm::mat4 r = glm::rotate(glm::mat4(1.0f), glm::radians(m.a * t), up);
                offset = glm::vec3(r * glm::vec4(offset, 0.0f));
                if (m.b != 0.0f) {
                    glm::vec3 side = glm::normalize(glm::cross(offset, up));
                    glm::mat4 e = glm::rotate(glm::mat4(1.0f), glm::radians(m.b * t), side);
                    offset = glm::vec3(e * glm::vec4(offset, 0.0f));
                }
                cam.eye = cam.target + offset;
                break;
            }
            case CameraMove::Kind::Pan: {
                glm::vec3 axis = cam.focal_axis();
                glm::vec3 right = glm::normalize(glm::cross(axis, cam.up));
                glm::vec3 up = glm::cross(right, axis);
                glm::vec3 d = (m.a * right + m.b * up) * (t * radius);
                cam.eye += d;
                cam.target += d;
                break;
            }
            case CameraMove::Kind::Zoom: {
                float k = std::pow(m.a, t);
                cam.half_height /= k;  // what an orthographic view zooms
                float half = glm::radians(cam.fov_y_deg) * 0.5f;
                cam.fov_y_deg = glm::degrees(2.0f * std::atan(std::tan(half) / k));
                break;
            }
            case CameraMove::Kind::Dolly:
                cam.eye = cam.target + (cam.eye - cam.target) * std::pow(m.a, t);
                // Moving an orthographic camera changes nothing seen: it narrows the view as
                // much, as coming closer would (what a wheel over an orthographic view does).
                cam.half_height *= std::pow(m.a, t);
                break;
            case CameraMove::Kind::Roll:
                cam.roll_deg += m.a * t;
                break;
            case CameraMove::Kind::Keyframes: {
                const auto& k = m.keys;
                float tt = std::clamp(t, k.front().t, k.back().t);
                std::size_t i = 0;
                while (i + 2 < k.size() && tt > k[i + 1].t) ++i;
                float s = (tt - k[i].t) / (k[i + 1].t - k[i].t);
                cam.eye = glm::mix(k[i].eye, k[i + 1].eye, s);
                cam.target = glm::mix(k[i].target, k[i + 1].target, s);
                cam.fov_y_deg = glm::mix(k[i].fov_y_deg, k[i + 1].fov_y_deg, s);
                cam.roll_deg = glm::mix(k[i].roll_deg, k[i + 1].roll_deg, s);
                break;
            }
        }
    }
    fit_clip_planes(cam, base.target, radius);
    return cam;
}

}  // namespace depict::scene
