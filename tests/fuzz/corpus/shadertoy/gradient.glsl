// A moving colour gradient: the smallest useful Shadertoy shader. Paste it into shadertoy.com and it
// runs unchanged; `rtr play gradient.glsl -o gradient.png` renders it headless.
void mainImage(out vec4 fragColor, in vec2 fragCoord)
{
    // 0..1 across the image, origin at the bottom-left as on Shadertoy.
    vec2 uv = fragCoord / iResolution.xy;
    vec3 col = 0.5 + 0.5 * cos(iTime + uv.xyx + vec3(0.0, 2.0, 4.0));
    // A thin white line along the diagonal shows which way is up.
    col = mix(col, vec3(1.0), smoothstep(0.006, 0.0, abs(uv.y - uv.x)));
    fragColor = vec4(col, 1.0);
}
