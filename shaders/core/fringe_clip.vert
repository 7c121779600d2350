// Anti-aliasing fringe along a clip edge (s25d/render/clip_plan.py): the clip part's contour
// where it crosses a clipped shaded part, drawn with that part's shading. The contour belongs
// to the clip part, so the normal is the clipped part's own field, evaluated per vertex as the
// grid evaluates it; `a_edge` is the signed distance to the clip edge in pixels.
#include "lib/window.glsl"
#include "lib/normal_field.glsl"

layout(location = 0) in vec2 a_px;
layout(location = 2) in float a_edge;
layout(location = 3) in float a_part;

out vec2 te_nxy;
out vec2 te_px;
out vec3 te_normal;
flat out int te_part;
out float te_winding;
out float te_edge;
out float te_contour;

void main()
{
    te_part = int(a_part);
    float distance;
    te_nxy = s25d_normal_xy(te_part, a_px, te_winding, distance);
    te_px = a_px;
    te_normal = s25d_complete_normal(te_nxy);
    te_edge = a_edge;
    te_contour = s25d_part_inside(te_part, te_winding) ? distance : -distance;
    gl_Position = s25d_clip_from_px(a_px);
}
