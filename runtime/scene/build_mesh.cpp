#include "runtime/scene/obj_loader.h"
#include "runtime/scene/primitives.h"
#include "runtime/scene/scene.h"

namespace lobe {

Mesh build_mesh(const Object& o, const Scene& scene) {
    const MeshParams& p = o.params;
    Mesh mesh;
    switch (o.kind) {
    case MeshKind::Sphere: mesh = make_sphere(p.radius, p.segments, p.rings); break;
    case MeshKind::Plane: mesh = make_plane(p.size, p.subdivisions); break;
    case MeshKind::Cube: mesh = make_cube(p.size, p.subdivisions); break;
    case MeshKind::Torus: mesh = make_torus(p.major_radius, p.minor_radius, p.segments, p.rings); break;
    case MeshKind::Obj: mesh = load_obj(o.file.is_absolute() ? o.file : scene.dir / o.file); break;
    }
    transform_mesh(mesh, o.transform.matrix());
    return mesh;
}

} // namespace lobe
