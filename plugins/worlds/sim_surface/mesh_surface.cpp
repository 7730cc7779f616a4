#include "mesh_surface.hpp"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <embree3/rtcore.h>
#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace mint::sim {

namespace {

using sdk::Vec3;

constexpr double kFarMm = 1e5;

struct Triangles {
  std::vector<Vec3> vertices, normals;  // per vertex, double
  std::vector<unsigned> indices;        // 3 per triangle
};

bool has_suffix(std::string name, const std::string& suffix) {
  std::transform(name.begin(), name.end(), name.begin(), [](unsigned char c) { return std::tolower(c); });
  return name.size() >= suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0;
}

Triangles read_triangles(const std::string& path) {
  Assimp::Importer importer;
  unsigned flags = aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_GenSmoothNormals |
                   aiProcess_PreTransformVertices | aiProcess_FindDegenerates | aiProcess_SortByPType;
  if (has_suffix(path, ".stl")) {
    // An STL carries facet normals only: drop them so that the shared vertices are joined and
    // smooth normals are made from the faces around each.
    importer.SetPropertyInteger(AI_CONFIG_PP_RVC_FLAGS, aiComponent_NORMALS);
    flags |= aiProcess_RemoveComponent;
  }
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const aiScene* scene = importer.ReadFile(path, flags);
  if (!scene || !scene->mRootNode)
    throw std::runtime_error(fmt::format("cannot read the mesh: {}", importer.GetErrorString()));
  Triangles t;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[m];
    if (!(mesh->mPrimitiveTypes & aiPrimitiveType_TRIANGLE) || !mesh->HasNormals()) continue;
    const auto base = static_cast<unsigned>(t.vertices.size());
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      const aiVector3D& p = mesh->mVertices[v];
      const aiVector3D& n = mesh->mNormals[v];
      t.vertices.emplace_back(p.x, p.y, p.z);
      t.normals.push_back(Vec3(n.x, n.y, n.z).normalized());
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;
      for (unsigned k = 0; k < 3; ++k) t.indices.push_back(base + face.mIndices[k]);
    }
  }
  for (const Vec3& v : t.vertices)
    if (!v.allFinite()) throw std::runtime_error("the mesh has a vertex that is not a finite number");
  if (t.indices.empty()) throw std::runtime_error("the mesh holds no triangle");
  return t;
}

class MeshSurface final : public Surface {
 public:
  MeshSurface(Triangles t, std::string path) : t_(std::move(t)), path_(std::move(path)) {
    device_ = rtcNewDevice("threads=1,verbose=0");
    if (!device_) throw std::runtime_error("Embree could not create a device");
    scene_ = rtcNewScene(device_);
    rtcSetSceneBuildQuality(scene_, RTC_BUILD_QUALITY_HIGH);
    RTCGeometry geom = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                          3 * sizeof(float), t_.vertices.size()));
    for (std::size_t i = 0; i < t_.vertices.size(); ++i)
      for (int k = 0; k < 3; ++k) v[3 * i + k] = static_cast<float>(t_.vertices[i][k]);
    auto* idx = static_cast<unsigned*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                               3 * sizeof(unsigned), t_.indices.size() / 3));
    std::copy(t_.indices.begin(), t_.indices.end(), idx);
    rtcCommitGeometry(geom);
    rtcAttachGeometry(scene_, geom);
    rtcReleaseGeometry(geom);
    rtcCommitScene(scene_);
  }
  ~MeshSurface() override {
    rtcReleaseScene(scene_);
    rtcReleaseDevice(device_);
  }
  MeshSurface(const MeshSurface&) = delete;
  MeshSurface& operator=(const MeshSurface&) = delete;

  SurfaceHit cast(const Vec3& o, const Vec3& d) const noexcept override {
    SurfaceHit h;
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRayHit rh{};
    rh.ray.org_x = static_cast<float>(o.x());
    rh.ray.org_y = static_cast<float>(o.y());
    rh.ray.org_z = static_cast<float>(o.z());
    rh.ray.dir_x = static_cast<float>(d.x());
    rh.ray.dir_y = static_cast<float>(d.y());
    rh.ray.dir_z = static_cast<float>(d.z());
    rh.ray.tnear = 0.0f;
    rh.ray.tfar = static_cast<float>(kFarMm);
    rh.ray.mask = 0xFFFFFFFFu;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(scene_, &context, &rh);
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return h;
    // Embree found the triangle in single precision; the distance and the barycentric
    // coordinates are computed again in double on it (Moller-Trumbore).
    const unsigned* tri = &t_.indices[3 * static_cast<std::size_t>(rh.hit.primID)];
    const Vec3& a = t_.vertices[tri[0]];
    const Vec3 e1 = t_.vertices[tri[1]] - a, e2 = t_.vertices[tri[2]] - a;
    const Vec3 p = d.cross(e2);
    const double det = e1.dot(p);
    if (std::abs(det) < 1e-300) return h;
    const Vec3 tv = o - a;
    const double u = tv.dot(p) / det;
    const Vec3 q = tv.cross(e1);
    const double v = d.dot(q) / det;
    const double s = e2.dot(q) / det;
    if (!(s >= 0.0)) return h;
    Vec3 n = (1.0 - u - v) * t_.normals[tri[0]] + u * t_.normals[tri[1]] + v * t_.normals[tri[2]];
    if (!(n.norm() > 0.0)) n = e1.cross(e2);
    n.normalize();
    if (n.dot(d) < 0.0) n = -n;  // into the part: the side the beam goes to
    h.distance_mm = s;
    h.normal = n;
    return h;
  }

  OriginCurvature curvature_at_origin() const noexcept override {
    constexpr double nan = std::numeric_limits<double>::quiet_NaN();
    return {nan, nan, Vec3::UnitX()};
  }
  std::string describe() const override {
    return fmt::format("mesh {} ({} triangles, {} vertices)", path_, triangles(), t_.vertices.size());
  }
  std::size_t triangles() const noexcept { return t_.indices.size() / 3; }

 private:
  Triangles t_;
  std::string path_;
  RTCDevice device_ = nullptr;
  RTCScene scene_ = nullptr;
};

}  // namespace

std::unique_ptr<Surface> load_mesh_surface(const std::string& path) {
  return std::make_unique<MeshSurface>(read_triangles(path), path);
}

std::unique_ptr<Surface> load_mesh_surface(const std::string& path, const sdk::Params& where) {
  try {
    return load_mesh_surface(path);
  } catch (const std::runtime_error& e) {
    where.fail("file", fmt::format("{}: {}", path, e.what()));
  }
}

std::size_t mesh_triangle_count(const Surface& s) noexcept {
  const auto* m = dynamic_cast<const MeshSurface*>(&s);
  return m ? m->triangles() : 0;
}

}  // namespace mint::sim
