// Environment mapping with a cube-map channel (note §6.1: the cube map as a projector function indexed by
// a direction). A sphere is ray-traced analytically; the reflected view direction r = reflect(d, n)
// looks up iChannel0 (samplerCube), the background is the cube map seen along the view ray. Dragging the
// mouse turns the camera; holding R (keyboard channel iChannel1, JavaScript keyCode 82) shows the
// normal instead of the reflection.
mat3 orbit(float yaw, float pitch) {
    float cy = cos(yaw), sy = sin(yaw), cp = cos(pitch), sp = sin(pitch);
    return mat3(cy, 0.0, -sy, 0.0, 1.0, 0.0, sy, 0.0, cy) * mat3(1.0, 0.0, 0.0, 0.0, cp, sp, 0.0, -sp, cp);
}

// Distance along the ray (origin o, unit direction d) to the unit sphere at the origin; -1 on a miss.
float hitSphere(vec3 o, vec3 d) {
    float b = dot(o, d);
    float c = dot(o, o) - 1.0;
    float h = b * b - c;
    return h < 0.0 ? -1.0 : -b - sqrt(h);
}

void mainImage(out vec4 fragColor, in vec2 fragCoord) {
    vec2 p = (2.0 * fragCoord - iResolution.xy) / iResolution.y;
    vec2 m = iMouse.z > 0.0 ? iMouse.xy / iResolution.xy - 0.5 : vec2(0.1 * iTime, 0.05);
    mat3 cam = orbit(6.2831 * m.x, clamp(3.0 * m.y, -1.2, 1.2));
    vec3 o = cam * vec3(0.0, 0.0, 2.6);
    vec3 d = cam * normalize(vec3(p, -1.1));

    vec3 col = texture(iChannel0, d).rgb;
    float t = hitSphere(o, d);
    if (t > 0.0) {
        vec3 n = normalize(o + t * d);
        vec3 r = reflect(d, n);
        // Schlick's Fresnel with F0 = 0.04 over a tinted base: grazing angles mirror more.
        float f = 0.04 + 0.96 * pow(1.0 - max(dot(-d, n), 0.0), 5.0);
        vec3 env = texture(iChannel0, r).rgb;
        col = mix(vec3(0.05, 0.07, 0.1) + 0.6 * env, env, f);
        if (texelFetch(iChannel1, ivec2(82, 0), 0).x > 0.5) col = 0.5 + 0.5 * n;
    }
    fragColor = vec4(col, 1.0);
}
