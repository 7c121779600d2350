// Dynamic grid: one vertex per patch, carrying the patch rectangle (pixels) and its part.
layout(location = 0) in vec4 a_rect;
layout(location = 1) in int a_part;
layout(location = 2) in vec2 a_levels;

out vec4 vc_rect;
flat out int vc_part;
out vec2 vc_levels;

void main()
{
    vc_rect = a_rect;
    vc_part = a_part;
    vc_levels = a_levels;
}
