// The shadow map pass (s25d.render.gl.shadow_pass): one full-screen triangle over the relief
// buffer, each texel's shadow term marched once for the surface seen there (lib/shadow_march.glsl),
// so the shape pass pays one filtered look-up per fragment however many parts overlap.
#include "lib/shadow_march.glsl"

in vec2 v_uv;

layout(location = 0) out vec4 o_shadow;

void main()
{
    vec2 px = gl_FragCoord.xy / s25d_map_info.x;  // target pixels
    vec4 r = texelFetch(s25d_relief, ivec2(px * s25d_relief_info.x), 0);
    float shadow = 0.0;
    if (r.y >= 0.0) {
        shadow = s25d_march_shadow(px, r);
    }
    o_shadow = vec4(shadow, 0.0, 0.0, 1.0);
}
