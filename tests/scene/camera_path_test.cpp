#include "depict/scene/camera_path.h"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "depict/core/error.h"
#include "helpers.h"

namespace depict::scene {
namespace {

Camera base() {
    Camera c;
    c.eye = {0, 0, 4};
    c.target = {0, 0, 0};
    return c;
}

float dist(glm::vec3 a, glm::vec3 b) { return glm::length(a - b); }

TEST(CameraPath, OrbitTurnsAboutUpAndKeepsDistance) {
    CameraPath p = CameraPath::parse("orbit:360");
    EXPECT_LT(dist(p.at(base(), 1.0f, 1.0f).eye, base().eye), 1e-4f);
    Camera q = CameraPath::parse("orbit:90").at(base(), 1.0f, 1.0f);
    EXPECT_LT(dist(q.eye, glm::vec3(4, 0, 0)), 1e-4f);  // +90° about +y takes +z to +x
    Camera h = p.at(base(), 0.5f, 1.0f);
    EXPECT_NEAR(glm::length(h.eye), 4.0f, 1e-4f);
    EXPECT_LT(dist(h.eye, glm::vec3(0, 0, -4)), 1e-4f);
    // Elevation raises the eye.
    Camera e = CameraPath::parse("orbit:0,30").at(base(), 1.0f, 1.0f);
    EXPECT_NEAR(std::asin(e.eye.y / 4.0f), glm::radians(30.0f), 1e-4f);
}

TEST(CameraPath, DollyZoomPanRoll) {
    Camera d = CameraPath::parse("dolly:0.5").at(base(), 1.0f, 1.0f);
    EXPECT_NEAR(glm::length(d.eye - d.target), 2.0f, 1e-5f);
    Camera z = CameraPath::parse("zoom:2").at(base(), 1.0f, 1.0f);
    EXPECT_NEAR(std::tan(glm::radians(z.fov_y_deg) / 2),
                std::tan(glm::radians(base().fov_y_deg) / 2) / 2, 1e-5f);
    Camera p = CameraPath::parse("pan:1,0").at(base(), 1.0f, 2.0f);
    EXPECT_LT(dist(p.eye - p.target, base().eye - base().target), 1e-5f);
    EXPECT_NEAR(p.target.x, 2.0f, 1e-5f);  // one radius to the right (+x seen from +z)
    Camera r = CameraPath::parse("roll:45").at(base(), 0.5f, 1.0f);
    EXPECT_FLOAT_EQ(r.roll_deg, 22.5f);
    Camera combo = CameraPath::parse("orbit:90+dolly:0.5").at(base(), 1.0f, 1.0f);
    EXPECT_LT(dist(combo.eye, glm::vec3(2, 0, 0)), 1e-4f);
}

TEST(CameraPath, OrthographicZoomAndDollyNarrowTheView) {
    // Moving an orthographic camera changes nothing seen: zoom and dolly scale its height, by
    // the factor at the end and a power of it on the way.
    Camera o = base();
    o.orthographic = true;
    o.half_height = 3.0f;
    EXPECT_NEAR(CameraPath::parse("zoom:2").at(o, 1.0f, 1.0f).half_height, 1.5f, 1e-5f);
    EXPECT_NEAR(CameraPath::parse("zoom:4").at(o, 0.5f, 1.0f).half_height, 1.5f, 1e-5f);
    const Camera d = CameraPath::parse("dolly:0.5").at(o, 1.0f, 1.0f);
    EXPECT_NEAR(d.half_height, 1.5f, 1e-5f);
    EXPECT_NEAR(glm::length(d.eye - d.target), 2.0f, 1e-5f);
    EXPECT_NEAR(CameraPath::parse("orbit:90").at(o, 1.0f, 1.0f).half_height, 3.0f, 1e-6f);
}

TEST(CameraPath, KeyframesInterpolate) {
    test::TempDir dir;
    test::write_text(dir / "k.json", R"([{"t":0,"eye":[0,0,4],"target":[0,0,0],"fov":30},
                                          {"t":1,"eye":[4,0,4],"target":[1,0,0],"fov":50}])");
    CameraPath p = CameraPath::parse("keyframes:" + (dir / "k.json").string());
    Camera mid = p.at(base(), 0.5f, 1.0f);
    EXPECT_LT(dist(mid.eye, glm::vec3(2, 0, 4)), 1e-5f);
    EXPECT_LT(dist(mid.target, glm::vec3(0.5f, 0, 0)), 1e-5f);
    EXPECT_NEAR(mid.fov_y_deg, 40.0f, 1e-4f);
}

TEST(CameraPath, FrameTimes) {
    EXPECT_EQ(CameraPath::frame_time(0, 1), 0.0f);
    EXPECT_EQ(CameraPath::frame_time(0, 5), 0.0f);
    EXPECT_EQ(CameraPath::frame_time(4, 5), 1.0f);
}

TEST(CameraPath, BadSpecsAreInputErrors) {
    test::TempDir dir;
    test::write_text(dir / "bad.json", "[{\"t\":0}]");
    test::write_text(
        dir / "badt.json",
        R"([{"t":"x","eye":[0,0,1],"target":[0,0,0]},{"t":1,"eye":[0,0,2],"target":[0,0,0]}])");
    for (const std::string& s : std::vector<std::string>{
             "spin:3", "orbit:abc", "orbit:", "zoom:-1", "pan:1", "dolly:0", "orbit:1,2,3",
             "keyframes:", "keyframes:/no/file.json", "keyframes:" + (dir / "bad.json").string(),
             "keyframes:" + (dir / "badt.json").string()})
        EXPECT_THROW(CameraPath::parse(s), InputError) << s;
    EXPECT_TRUE(CameraPath::parse("").empty());
}

}  // namespace
}  // namespace depict::scene
