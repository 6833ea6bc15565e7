#include "reconsim/render/WrapGeometry.h"

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <functional>

#include "reconsim/model/wrap/WrapShapes.h"

namespace reconsim::render {

namespace {

constexpr double kPi = 3.14159265358979323846;

// The mesh under construction: points with their normals, and triangles.
struct Mesh {
  vtkNew<vtkPoints> points;
  vtkNew<vtkDoubleArray> normals;
  vtkNew<vtkCellArray> triangles;
  Mesh() {
    points->SetDataTypeToDouble();
    normals->SetNumberOfComponents(3);
    normals->SetName("Normals");
  }
  vtkIdType add(const Eigen::Vector3d& x, const Eigen::Vector3d& n) {
    const Eigen::Vector3d unit = n.norm() > 0 ? Eigen::Vector3d(n.normalized()) : n;
    normals->InsertNextTuple(unit.data());
    return points->InsertNextPoint(x.data());
  }
  void triangle(vtkIdType a, vtkIdType b, vtkIdType c) {
    const vtkIdType ids[3] = {a, b, c};
    triangles->InsertNextCell(3, ids);
  }
  // A grid of (u, v) samples, u periodic round `nu` steps, v over `nv` steps (nv + 1
  // rows, or nv rows when v is periodic too), as two triangles per cell facing
  // dx/du x dx/dv (the callers choose u and v so that this is outward).
  using Sample = std::function<void(double u, double v, Eigen::Vector3d& x, Eigen::Vector3d& n)>;
  void grid(int nu, int nv, double v0, double v1, bool v_periodic, const Sample& sample) {
    const int rows = v_periodic ? nv : nv + 1;
    const vtkIdType first = points->GetNumberOfPoints();
    for (int j = 0; j < rows; ++j) {
      const double v = v0 + (v1 - v0) * j / nv;
      for (int i = 0; i < nu; ++i) {
        Eigen::Vector3d x, n;
        sample(2.0 * kPi * i / nu, v, x, n);
        add(x, n);
      }
    }
    auto id = [&](int i, int j) {
      return first + static_cast<vtkIdType>((j % rows) * nu + (i % nu));
    };
    for (int j = 0; j < nv; ++j) {
      for (int i = 0; i < nu; ++i) {
        triangle(id(i, j), id(i + 1, j), id(i + 1, j + 1));
        triangle(id(i, j), id(i + 1, j + 1), id(i, j + 1));
      }
    }
  }
  vtkSmartPointer<vtkPolyData> poly_data() {
    auto data = vtkSmartPointer<vtkPolyData>::New();
    data->SetPoints(points);
    data->SetPolys(triangles);
    data->GetPointData()->SetNormals(normals);
    return data;
  }
};

// Round a z axis: x = cos u, y = sin u.
Eigen::Vector3d radial(double u) { return {std::cos(u), std::sin(u), 0.0}; }

void add_ellipsoid(Mesh& mesh, int around, const Eigen::Vector3d& a) {
  // v from the -z pole to the +z pole; the normal of (x/a)^2 + ... = 1 is x / a^2.
  mesh.grid(around, std::max(4, around / 2), kPi, 0.0, false,
            [&](double u, double v, Eigen::Vector3d& x, Eigen::Vector3d& n) {
              const Eigen::Vector3d unit(std::sin(v) * std::cos(u), std::sin(v) * std::sin(u),
                                         std::cos(v));
              x = unit.cwiseProduct(a);
              n = unit.cwiseQuotient(a);
            });
}

void add_cylinder(Mesh& mesh, int around, double r, double length) {
  const double h = 0.5 * length;
  mesh.grid(around, 1, -h, h, false, [&](double u, double z, Eigen::Vector3d& x, Eigen::Vector3d& n) {
    n = radial(u);
    x = r * n + Eigen::Vector3d(0, 0, z);
  });
  // The caps: fans round their centres, with their own (axial) normals.
  for (const double side : {1.0, -1.0}) {
    const Eigen::Vector3d normal(0, 0, side);
    const vtkIdType centre = mesh.add(Eigen::Vector3d(0, 0, side * h), normal);
    const vtkIdType first = mesh.points->GetNumberOfPoints();
    for (int i = 0; i < around; ++i) {
      mesh.add(r * radial(2.0 * kPi * i / around) + Eigen::Vector3d(0, 0, side * h), normal);
    }
    for (int i = 0; i < around; ++i) {
      const vtkIdType a = first + i;
      const vtkIdType b = first + (i + 1) % around;
      if (side > 0) {
        mesh.triangle(centre, a, b);
      } else {
        mesh.triangle(centre, b, a);
      }
    }
  }
}

void add_torus(Mesh& mesh, int around, double ring, double tube) {
  // u round the ring, v round the tube (from the outer equator over the top).
  const int tube_steps = std::max(8, around / 2);
  mesh.grid(around, tube_steps, 0.0, 2.0 * kPi, true,
            [&](double u, double v, Eigen::Vector3d& x, Eigen::Vector3d& n) {
              const Eigen::Vector3d out = radial(u);
              n = std::cos(v) * out + Eigen::Vector3d(0, 0, std::sin(v));
              x = ring * out + tube * n;
            });
}

}  // namespace

vtkSmartPointer<vtkPolyData> wrap_surface(const WrapObject& object, int around) {
  around = std::max(8, around);
  Mesh mesh;
  switch (object.shape) {
    case WrapShape::Sphere:
      add_ellipsoid(mesh, around, Eigen::Vector3d::Constant(object.radius));
      break;
    case WrapShape::Cylinder:
      add_cylinder(mesh, around, object.radius, object.length);
      break;
    case WrapShape::Ellipsoid:
      add_ellipsoid(mesh, around, object.dimensions);
      break;
    case WrapShape::Torus:
      add_torus(mesh, around, object.outer_radius, object.inner_radius);
      break;
  }
  return mesh.poly_data();
}

RigidTransform wrap_to_root(const WrapObject& object, const State& state) {
  const RigidTransform local{wrap::wrap_rotation(object), object.translation};
  const bool placed =
      object.segment >= 0 && static_cast<std::size_t>(object.segment) < state.segment_to_root.size();
  return placed ? state.segment_to_root[object.segment] * local : local;
}

}  // namespace reconsim::render
