#version 330 core
// The glyph's coverage (the font texture's one channel) as the colour's alpha.
in vec2 v_uv;
in vec4 v_color;
uniform sampler2D u_font;
out vec4 o_color;
void main() {
    o_color = vec4(v_color.rgb, v_color.a * texture(u_font, v_uv).r);
}
