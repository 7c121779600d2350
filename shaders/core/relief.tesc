// The relief pass's tessellation (s25d.render.gl.shadow_pass): the shape pass's levels scaled by
// s25d_relief_info.w (the relief buffer is coarser than the image), at least 1.
#include "lib/shadow_block.glsl"

layout(vertices = 1) out;

in vec4 vc_rect[];
flat in int vc_part[];
in vec2 vc_levels[];
patch out vec4 tc_rect;
patch out int tc_part;

void main()
{
    vec2 level = max(ceil(vc_levels[0] * s25d_relief_info.w), vec2(1.0));
    gl_TessLevelOuter[0] = level.y;
    gl_TessLevelOuter[1] = level.x;
    gl_TessLevelOuter[2] = level.y;
    gl_TessLevelOuter[3] = level.x;
    gl_TessLevelInner[0] = level.x;
    gl_TessLevelInner[1] = level.y;
    tc_rect = vc_rect[0];
    tc_part = vc_part[0];
}
