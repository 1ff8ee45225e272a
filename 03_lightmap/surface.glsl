// The room's six surfaces and their light-map coordinates (lightmap.h), shared by 03 and 04:
// a point p = origin + s u + t v of surface k has light-map coordinates (s, t, layer k).
uniform vec3 u_surface_origin[6];
uniform vec3 u_surface_u[6];
uniform vec3 u_surface_v[6];

int lightmap_surface_of(vec3 n)
{
    vec3 a = abs(n);
    if (a.y >= a.x && a.y >= a.z)
        return n.y > 0.0 ? 0 : 1;
    if (a.x >= a.z)
        return n.x > 0.0 ? 2 : 3;
    return n.z > 0.0 ? 4 : 5;
}

vec3 lightmap_coord(vec3 p, vec3 n)
{
    int k = lightmap_surface_of(n);
    vec3 d = p - u_surface_origin[k], u = u_surface_u[k], v = u_surface_v[k];
    return vec3(dot(d, u) / dot(u, u), dot(d, v) / dot(v, v), float(k));
}
