// Sphere tracing a signed distance field: a sphere resting on a checkered floor, a sun light with a
// soft shadow, and ambient occlusion from the distance field itself. The camera orbits with iTime;
// dragging (iMouse) turns it by hand.
float sdSphere(vec3 p, float r) { return length(p) - r; }
float sdTorus(vec3 p, vec2 t) { return length(vec2(length(p.xz) - t.x, p.y)) - t.y; }

// Distance to the scene; .y names the material (0 floor, 1 sphere, 2 torus).
vec2 map(vec3 p)
{
    vec2 d = vec2(p.y + 1.0, 0.0);
    float s = sdSphere(p - vec3(0.0, 0.0, 0.0), 1.0);
    if (s < d.x) d = vec2(s, 1.0);
    float t = sdTorus(p - vec3(0.0, -0.6, 0.0), vec2(1.8, 0.25));
    if (t < d.x) d = vec2(t, 2.0);
    return d;
}

vec3 normalAt(vec3 p)
{
    const vec2 e = vec2(1e-3, 0.0);
    return normalize(vec3(map(p + e.xyy).x - map(p - e.xyy).x,
                          map(p + e.yxy).x - map(p - e.yxy).x,
                          map(p + e.yyx).x - map(p - e.yyx).x));
}

vec2 march(vec3 ro, vec3 rd)
{
    float t = 0.0;
    for (int i = 0; i < 128; i++) {
        vec2 h = map(ro + rd * t);
        if (h.x < 1e-4 * t) return vec2(t, h.y);
        t += h.x;
        if (t > 40.0) break;
    }
    return vec2(-1.0);
}

float softShadow(vec3 ro, vec3 rd)
{
    float res = 1.0, t = 0.02;
    for (int i = 0; i < 48 && t < 12.0; i++) {
        float h = map(ro + rd * t).x;
        res = min(res, 10.0 * h / t);
        if (res < 1e-3) break;
        t += clamp(h, 0.02, 0.5);
    }
    return clamp(res, 0.0, 1.0);
}

float occlusion(vec3 p, vec3 n)
{
    float occ = 0.0, w = 1.0;
    for (int i = 1; i <= 5; i++) {
        float h = 0.06 * float(i);
        occ += w * (h - map(p + n * h).x);
        w *= 0.7;
    }
    return clamp(1.0 - 2.5 * occ, 0.0, 1.0);
}

void mainImage(out vec4 fragColor, in vec2 fragCoord)
{
    vec2 p = (2.0 * fragCoord - iResolution.xy) / iResolution.y;
    float yaw = 0.3 * iTime + (iMouse.z > 0.0 ? 6.2831 * iMouse.x / iResolution.x : 0.6);
    vec3 ro = vec3(5.0 * sin(yaw), 1.6, 5.0 * cos(yaw));
    vec3 fw = normalize(-ro);
    vec3 rt = normalize(cross(fw, vec3(0.0, 1.0, 0.0)));
    vec3 up = cross(rt, fw);
    vec3 rd = normalize(p.x * rt + p.y * up + 1.8 * fw);

    vec3 sky = mix(vec3(0.75, 0.85, 1.0), vec3(0.25, 0.45, 0.85), clamp(rd.y * 1.5, 0.0, 1.0));
    vec3 col = sky;
    vec2 hit = march(ro, rd);
    if (hit.x > 0.0) {
        vec3 pos = ro + rd * hit.x;
        vec3 n = normalAt(pos);
        vec3 albedo = vec3(0.9, 0.35, 0.2);
        if (hit.y < 0.5) {
            float c = mod(floor(pos.x) + floor(pos.z), 2.0);
            albedo = mix(vec3(0.25), vec3(0.75), c);
        } else if (hit.y > 1.5) {
            albedo = vec3(0.2, 0.55, 0.9);
        }
        vec3 sun = normalize(vec3(0.6, 0.8, 0.3));
        float diffuse = max(dot(n, sun), 0.0) * softShadow(pos + n * 1e-3, sun);
        float ao = occlusion(pos, n);
        vec3 h = normalize(sun - rd);
        float spec = pow(max(dot(n, h), 0.0), 48.0) * diffuse;
        col = albedo * (vec3(1.0, 0.95, 0.85) * diffuse + 0.25 * ao * sky) + 0.4 * spec;
        col = mix(col, sky, 1.0 - exp(-0.002 * hit.x * hit.x)); // distance fog
    }
    col = pow(col, vec3(1.0 / 2.2)); // a gamma by hand, as Shadertoy shaders do (the target stores it as is)
    fragColor = vec4(col, 1.0);
}
