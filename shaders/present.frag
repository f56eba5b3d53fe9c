// Presents a rendered frame: its texture stretched over the window's framebuffer (shade.vert's
// full-screen triangle).
in vec2 vUv;
uniform sampler2D uFrame;
out vec4 fragColor;
void main() { fragColor = texture(uFrame, vUv); }
