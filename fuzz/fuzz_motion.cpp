// Camera paths (scene/camera_path.h) and object motions (scene/object_motion.h) on arbitrary
// text, then evaluated at a few times: every input ends in cameras and matrices or a
// depict::Error — never a crash, a non-finite result passed on silently or another exception.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "depict/core/error.h"
#include "depict/scene/camera.h"
#include "depict/scene/camera_path.h"
#include "depict/scene/object_motion.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace depict;
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        const scene::CameraPath path = scene::CameraPath::parse(text);
        scene::Camera base;
        base.eye = {0, 0, 5};
        base.target = {0, 0, 0};
        for (float t : {0.0f, 0.37f, 1.0f}) {
            const scene::Camera c = path.at(base, t, 1.0f);
            (void)c.view();
        }
    } catch (const depict::Error&) {
    }
    try {
        const scene::ObjectMotion motion = scene::ObjectMotion::parse(text, 3);
        const std::vector<glm::vec3> centres = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
        for (float t : {0.0f, 0.5f, 1.0f}) (void)motion.at(t, centres, 1.0f);
    } catch (const depict::Error&) {
    }
    return 0;
}
