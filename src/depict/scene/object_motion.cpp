#include "depict/scene/object_motion.h"

#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <sstream>

#include "depict/core/error.h"
#include "depict/scene/camera_path.h"

namespace depict::scene {
namespace {

std::vector<std::string> split(const std::string& s, char sep) {
    std::vector<std::string> out;
    std::stringstream ss(s);
    std::string tok;
    while (std::getline(ss, tok, sep)) out.push_back(tok);
    if (!s.empty() && s.back() == sep) out.emplace_back();
    return out;
}

float number(const std::string& tok, const std::string& part) {
    return parse_number(tok, "object motion '" + part + "'");
}

}  // namespace

ObjectMotion ObjectMotion::parse(const std::string& spec, std::size_t object_count) {
    ObjectMotion m;
    if (spec.empty()) return m;
    const std::size_t objects = std::max<std::size_t>(1, object_count);
    for (const std::string& part : split(spec, '+')) {
        const std::vector<std::string> f = split(part, ':');
        if (f.size() != 3 || f[0].empty() || f[1].empty())
            throw InputError("object motion '" + part +
                             "': expected OBJECT:KIND:ARGS (e.g. 0:spin:90,y)");
        ObjectMove mv;
        if (f[0] == "*") {
            mv.object = ObjectMove::kAll;
        } else {
            std::size_t used = 0;
            unsigned long id = 0;
            try {
                id = std::stoul(f[0], &used);
            } catch (const std::exception&) {
                used = 0;
            }
            if (used != f[0].size() || f[0][0] == '-')
                throw InputError("object motion '" + part + "': '" + f[0] +
                                 "' is not an object id (a number or *)");
            if (id >= objects)
                throw InputError("object motion '" + part + "': object " + f[0] +
                                 " does not exist (the mesh has " + std::to_string(objects) +
                                 (objects == 1
                                      ? " object, id 0)"
                                      : " objects, ids 0 to " + std::to_string(objects - 1) + ")"));
            mv.object = static_cast<std::uint32_t>(id);
        }
        const std::vector<std::string> args = split(f[2], ',');
        if (f[1] == "spin") {
            mv.kind = ObjectMove::Kind::Spin;
            if (args.empty() || args[0].empty())
                throw InputError("object motion '" + part + "': spin needs DEG[,AXIS]");
            mv.amount = number(args[0], part);
            if (args.size() == 2) {
                const std::string& a = args[1];
                if (a == "x" || a == "X")
                    mv.vector = {1, 0, 0};
                else if (a == "y" || a == "Y")
                    mv.vector = {0, 1, 0};
                else if (a == "z" || a == "Z")
                    mv.vector = {0, 0, 1};
                else
                    throw InputError("object motion '" + part + "': axis '" + a +
                                     "' must be x, y, z or three numbers");
            } else if (args.size() == 4) {
                mv.vector = {number(args[1], part), number(args[2], part), number(args[3], part)};
                if (glm::length(mv.vector) < 1e-6f)
                    throw InputError("object motion '" + part + "': the axis is zero");
                mv.vector = glm::normalize(mv.vector);
            } else if (args.size() != 1) {
                throw InputError("object motion '" + part + "': spin takes DEG[,AXIS]");
            }
        } else if (f[1] == "move") {
            mv.kind = ObjectMove::Kind::Move;
            if (args.size() != 3)
                throw InputError("object motion '" + part + "': move takes DX,DY,DZ");
            mv.vector = {number(args[0], part), number(args[1], part), number(args[2], part)};
        } else if (f[1] == "scale") {
            mv.kind = ObjectMove::Kind::Scale;
            if (args.size() != 1)
                throw InputError("object motion '" + part + "': scale takes FACTOR");
            mv.amount = number(args[0], part);
            if (!(mv.amount > 0.0f))
                throw InputError("object motion '" + part + "': the factor must be > 0");
        } else {
            throw InputError("object motion '" + part + "': unknown kind '" + f[1] +
                             "' (valid: spin, move, scale)");
        }
        m.moves_.push_back(mv);
    }
    return m;
}

std::vector<glm::mat4> ObjectMotion::at(float t, const std::vector<glm::vec3>& centres,
                                        float radius) const {
    std::vector<glm::mat4> models(centres.size(), glm::mat4(1.0f));
    for (std::size_t k = 0; k < centres.size(); ++k) {
        glm::vec3 c = centres[k];
        for (const ObjectMove& mv : moves_) {
            if (mv.object != ObjectMove::kAll && mv.object != k) continue;
            glm::mat4 step(1.0f);
            switch (mv.kind) {
                case ObjectMove::Kind::Spin:
                    step = glm::translate(glm::mat4(1.0f), c) *
                           glm::rotate(glm::mat4(1.0f), glm::radians(mv.amount * t), mv.vector) *
                           glm::translate(glm::mat4(1.0f), -c);
                    break;
                case ObjectMove::Kind::Move:
                    step = glm::translate(glm::mat4(1.0f), mv.vector * (radius * t));
                    c += mv.vector * (radius * t);
                    break;
                case ObjectMove::Kind::Scale: {
                    // Geometric in t, so equal frame steps give equal apparent zoom.
                    const float s = std::pow(mv.amount, t);
                    step = glm::translate(glm::mat4(1.0f), c) *
                           glm::scale(glm::mat4(1.0f), glm::vec3(s)) *
                           glm::translate(glm::mat4(1.0f), -c);
                    break;
                }
            }
            models[k] = step * models[k];
        }
    }
    return models;
}

}  // namespace depict::scene
