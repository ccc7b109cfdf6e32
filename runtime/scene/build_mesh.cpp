#include <algorithm>
#include <cmath>

#include "runtime/scene/obj_loader.h"
#include "runtime/scene/primitives.h"
#include "runtime/scene/scene.h"

namespace lobe {

namespace {
// A built-in mesh's segment count times the scene's tessellation factor (1: as written).
int tessellate(int n, double factor, int lo) {
    return static_cast<int>(std::clamp<long>(std::lround(n * factor), lo, 4096));
}
} // namespace

Mesh build_mesh(const Object& o, const Scene& scene, int threads) {
    MeshParams p = o.params;
    const double t = scene.quality.tessellation;
    if (t != 1.0) {
        p.segments = tessellate(p.segments, t, 3);
        p.rings = tessellate(p.rings, t, o.kind == MeshKind::Torus ? 3 : 2);
        p.subdivisions = tessellate(p.subdivisions, t, 1);
    }
    Mesh mesh;
    switch (o.kind) {
    case MeshKind::Sphere: mesh = make_sphere(p.radius, p.segments, p.rings); break;
    case MeshKind::Plane: mesh = make_plane(p.size, p.subdivisions); break;
    case MeshKind::Cube: mesh = make_cube(p.size, p.subdivisions); break;
    case MeshKind::Torus: mesh = make_torus(p.major_radius, p.minor_radius, p.segments, p.rings); break;
    case MeshKind::Obj: mesh = load_obj(o.file.is_absolute() ? o.file : scene.dir / o.file, threads); break;
    }
    transform_mesh(mesh, o.transform.matrix());
    return mesh;
}

} // namespace lobe
