// The shadow map's blur (s25d.render.gl.shadow_pass): four bilinear taps half a texel apart, a
// tent over 3x3 texels of the marched map, so that the march's jitter, where a shadow's edge is
// soft, does not show as speckles. Once per map texel, not per grid vertex or fragment.
layout(binding = 0) uniform sampler2D s25d_marched_shadow;  // s25d.render.gl.shadow_pass.RELIEF_UNIT

layout(location = 0) out vec4 o_shadow;

void main()
{
    vec2 size = vec2(textureSize(s25d_marched_shadow, 0));
    vec2 uv = gl_FragCoord.xy / size;
    vec2 half_texel = 0.5 / size;
    float shadow = 0.25 * (texture(s25d_marched_shadow, uv + vec2(-half_texel.x, -half_texel.y)).r
                         + texture(s25d_marched_shadow, uv + vec2(half_texel.x, -half_texel.y)).r
                         + texture(s25d_marched_shadow, uv + vec2(-half_texel.x, half_texel.y)).r
                         + texture(s25d_marched_shadow, uv + vec2(half_texel.x, half_texel.y)).r);
    o_shadow = vec4(shadow, 0.0, 0.0, 1.0);
}
