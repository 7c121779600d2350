// The relief pass (s25d.render.gl.shadow_pass): each shaded part's height and slopes where it is
// inside its contour (by the grid's signed distance to it, S25D_CONTOUR: no stencil), drawn back to front without
// blending so that every texel keeps the part seen there. See lib/shadow_march.glsl for the texel.
#include "lib/normal_field.glsl"
#include "lib/shadow_block.glsl"

in vec2 te_nxy;
in vec2 te_px;
in vec3 te_normal;
flat in int te_part;
in float te_winding;
in float te_contour;

layout(location = 0) out vec4 o_relief;

void main()
{
    if (te_contour < 0.0) {
        discard;
    }
    vec3 n = s25d_complete_normal(te_nxy);
    vec4 info = s25d_part_texel(te_part, 2);
    o_relief = vec4(info.y + info.z * n.z, float(te_part), -n.xy / max(n.z, S25D_SLOPE_FLOOR));
}
