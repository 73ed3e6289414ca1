// The view vector v of n·v and v·r: toward the viewer from a view-space point. In perspective it
// points at the eye (the origin) and turns across the picture; in an orthographic view (the
// projection's last row is (0, 0, 0, 1): scene/camera.h) it is the view axis, +z, everywhere,
// and distances to the eye are depths along that axis.
uniform mat4 u_projection;

bool orthographic_view() { return u_projection[3][3] == 1.0; }

vec3 toward_viewer(vec3 p) { return orthographic_view() ? vec3(0.0, 0.0, 1.0) : normalize(-p); }
