// The march behind the shadow map (core/shadow_map.frag).
// Cast shadows and self-shadowing (s25d.render.gl.shadow_pass): the shadow term of a relief texel,
// marched along each shadow-casting light's direction on screen through the relief buffer,
// a screen-space height field of every visible shaded part drawn before the shape pass.
// A relief texel holds (height, part, slope.xy): the height is the part's anchor depth plus
// its half extent times n_z (view space, model units, larger is nearer the viewer), the slope
// the normal field's -n_xy / n_z. Another part occludes by its height; the fragment's own part
// by its height integrated from its slopes along the ray, so the creases and ridges that the
// normal field carries shadow the part itself where the light grazes. A part drawn in front of
// the fragment's is a solid between its height and that height mirrored about its anchor's
// depth (a sphere for a disc); a part drawn behind it occludes nothing (the issue's "a part's
// relief occludes the parts behind it").
#include "lib/host.glsl"
#include "lib/parts.glsl"
#include "lib/shadow_block.glsl"

layout(binding = 0) uniform sampler2D s25d_relief;

// One light's visibility (1 lit, 0 shadowed) from target pixel px at height h0 of part `part`.
float s25d_light_visibility(int i, vec2 px, int part, float h0)
{
    vec3 l = s25d_shadow_light[i].xyz;
    float lxy = length(l.xy);
    if (lxy < 1e-4) {
        return 1.0;  // head-on: a height field seen from its light casts nothing on itself
    }
    vec2 dir = l.xy / lxy;
    float unit = s25d_view_from_px.x;  // model units per target pixel
    float rise = l.z / lxy * unit;     // the ray's height gained per target pixel along dir
    float reach = s25d_shadow_weight[i].y;
    if (rise > 1e-6) {
        reach = min(reach, max(s25d_relief_info.y - h0, 0.0) / rise);  // above the highest relief nothing occludes
    }
    // Nor beyond the relief's box: the steps are spent where occluders can be (finer steps,
    // less noise from the jitter).
    vec2 safe = vec2(abs(dir.x) > 1e-6 ? dir.x : 1e-6, abs(dir.y) > 1e-6 ? dir.y : 1e-6);
    vec2 exits = max((s25d_relief_box.xy - px) / safe, (s25d_relief_box.zw - px) / safe);
    reach = min(reach, min(exits.x, exits.y));
    // Up to the light's step count, and no more than one step per relief texel the ray crosses:
    // finer steps would read the same texels again.
    int steps = min(int(s25d_shadow_weight[i].z), int(ceil(reach * s25d_relief_info.x)) + 1);
    if (reach < 1.0 || steps < 1) {
        return 1.0;
    }
    float spread = s25d_shadow_light[i].w;
    float bias = s25d_relief_info.z;
    vec2 size = vec2(textureSize(s25d_relief, 0));
    // Interleaved gradient noise staggers the samples from map texel to map texel (no banding);
    // taken per texel, not per target pixel, which would repeat it in long streaks along x.
    float jitter = fract(52.9829189 * fract(dot(floor(px * s25d_map_info.x), vec2(0.06711056, 0.00583715))));
    float step_px = reach / float(steps);
    float own = h0;  // the own part's surface under the ray, integrated from its slopes
    float visible = 1.0;
    for (int k = 0; k < steps; ++k) {
        float t = (float(k) + jitter) * step_px;
        vec2 q = px + dir * t;
        if (any(lessThan(q, s25d_relief_box.xy)) || any(greaterThanEqual(q, s25d_relief_box.zw))) {
            break;  // beyond the shaded parts: nothing there occludes (and the buffer is not cleared there)
        }
        ivec2 texel = min(ivec2(q * s25d_relief_info.x), ivec2(size) - 1);
        vec4 r = texelFetch(s25d_relief, texel, 0);
        float ray = h0 + rise * t;
        int seen = int(r.y);
        float over;  // how deep the ray is inside the occluder (height units), negative outside
        if (seen == part) {
            own += dot(r.zw, dir) * unit * (k == 0 ? t : step_px);
            over = own - ray - bias;
        } else if (seen > part) {
            // A part drawn in front of this one (parts are numbered back to front) is a solid as
            // thick behind its anchor as it stands out in front (its back face mirrors its front
            // about the depth), so a ray passing behind it is lit. A part drawn behind this one
            // casts nothing on it: this part covers it there, however high its relief.
            float depth = s25d_part_texel(seen, 2).y;
            over = min(r.x - ray, ray - (2.0 * depth - r.x)) - bias;
        } else {
            continue;  // the background, or a part behind this one
        }
        float penumbra = spread * t * unit + bias;
        visible = min(visible, clamp(0.5 - over / penumbra, 0.0, 1.0));
        if (visible <= 0.0) {
            break;
        }
    }
    return visible;
}

// The shadow term of relief texel `r` seen at target pixel px: 0 in full light, 1 where every
// shadow-casting light is blocked at full strength (each light's share of the shadow-casting
// lights' brightness). A surface that faces away from a light is in its shade without a march,
// entering it over a band of n.l (S25D_TERMINATOR) rather than at once: the map is coarse, a
// step there would show its texels as a staircase along the terminator.
const float S25D_TERMINATOR = 0.3;

float s25d_march_shadow(vec2 px, vec4 r)
{
    int part = int(r.y);
    vec3 n = normalize(vec3(-r.zw, 1.0));
    float shadow = 0.0;
    for (int i = 0; i < s25d_shadow_count; ++i) {
        float facing = smoothstep(-S25D_TERMINATOR, 0.0, dot(n, s25d_shadow_light[i].xyz));
        float visible = facing <= 0.0 ? 0.0 : facing * s25d_light_visibility(i, px, part, r.x);
        shadow += s25d_shadow_weight[i].x * (1.0 - visible);
    }
    return clamp(shadow, 0.0, 1.0);
}
