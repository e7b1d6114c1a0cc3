// An analogue clock face driven by iDate (seconds since midnight in .w). Headless runs take a fixed
// start date (--date, default 2000-01-01T00:00:00) that advances with iTime, so the output is repeatable:
//   rtr play clock.glsl -o clock.png --date 2024-06-01T10:09:30
float segment(vec2 p, vec2 a, vec2 b)
{
    vec2 pa = p - a, ba = b - a;
    float h = clamp(dot(pa, ba) / dot(ba, ba), 0.0, 1.0);
    return length(pa - ba * h);
}

// A hand at `turns` of a full turn clockwise from twelve o'clock.
float hand(vec2 p, float turns, float len, float width)
{
    float a = 6.2831853 * turns;
    return smoothstep(width, width - 0.01, segment(p, vec2(0.0), len * vec2(sin(a), cos(a))));
}

void mainImage(out vec4 fragColor, in vec2 fragCoord)
{
    vec2 p = (2.0 * fragCoord - iResolution.xy) / iResolution.y;
    float s = iDate.w;
    float r = length(p);
    vec3 col = mix(vec3(0.12, 0.13, 0.16), vec3(0.05), smoothstep(0.0, 1.4, r));
    float face = smoothstep(0.86, 0.85, r);
    col = mix(col, vec3(0.93, 0.91, 0.86), face);
    // Twelve hour ticks.
    float a = atan(p.x, p.y) / 6.2831853 * 12.0;
    float tick = smoothstep(0.05, 0.035, abs(fract(a + 0.5) - 0.5)) * step(0.70, r) * step(r, 0.80);
    col = mix(col, vec3(0.1), tick * face);
    col = mix(col, vec3(0.1), hand(p, s / 43200.0, 0.45, 0.035));          // hours
    col = mix(col, vec3(0.1), hand(p, s / 3600.0, 0.70, 0.025));           // minutes
    col = mix(col, vec3(0.8, 0.1, 0.1), hand(p, floor(s) / 60.0, 0.78, 0.012)); // seconds
    col = mix(col, vec3(0.8, 0.1, 0.1), smoothstep(0.04, 0.03, r));
    fragColor = vec4(col, 1.0);
}
