// SPDX-License-Identifier: GPL-3.0-or-later
// powercrust._powercrust: the C++ library for Python. The keyword interface
// (powercrust.reconstruct) is in powercrust/__init__.py.
#include <optional>
#include <string>

#include <pybind11/pybind11.h>

#include "array_out.h"
#include "points_input.h"
#include "powercrust/error.h"
#include "powercrust/mesh/point_io.h"
#include "powercrust/reconstruct.h"
#include "progress_bridge.h"
#include "result_object.h"

namespace py = pybind11;

namespace powercrust::python {

void bind_options(py::module_& m);

namespace {

// The library runs without the GIL; the input is copied once, into the
// vector it takes, and freed before the result is handed over.
ResultObject run(const py::object& points, const py::object& normals, const Options& options,
                 py::object progress) {
  validate(options);
  ProgressBridge bridge(std::move(progress));
  std::vector<Point> samples = points_from_array(points);
  std::vector<Point> sample_normals;
  if (!normals.is_none()) sample_normals = points_from_array(normals, "normals");
  std::optional<ResultObject> out;
  try {
    py::gil_scoped_release release;
    Result result = reconstruct_with_normals(samples, sample_normals, options, bridge.callback());
    std::vector<Point>().swap(samples);
    std::vector<Point>().swap(sample_normals);
    out.emplace(std::move(result));
  } catch (const Cancelled&) {
    bridge.rethrow_python_error();  // KeyboardInterrupt or the callback's own
    throw;                          // the callback returned False
  }
  return std::move(*out);
}

py::array_t<double> read_points(const std::string& path, bool skip_nonfinite) {
  mesh::PointCloudData cloud;
  {
    py::gil_scoped_release release;
    cloud = mesh::read_point_file(path, {skip_nonfinite});
  }
  return points_array(cloud.points, /*writable=*/true);
}

void bind_phases(py::module_& m) {
  py::enum_<Phase>(m, "Phase", "The steps of the algorithm, in the order they run.")
      .value("Preparing", Phase::Preparing)
      .value("Denoising", Phase::Denoising)
      .value("Delaunay", Phase::Delaunay)
      .value("Poles", Phase::Poles)
      .value("PowerDiagram", Phase::PowerDiagram)
      .value("Labeling", Phase::Labeling)
      .value("Refinement", Phase::Refinement)
      .value("Crust", Phase::Crust)
      .value("PowerShape", Phase::PowerShape);
}

}  // namespace
}  // namespace powercrust::python

PYBIND11_MODULE(_powercrust, m) {
  namespace pp = powercrust::python;
  m.doc() = "The power crust (Amenta, Choi, Kolluri 2001): the compiled part of powercrust.";
  // Translators are tried newest first: Cancelled before its base Error.
  const auto& error = py::register_exception<powercrust::Error>(m, "Error", PyExc_ValueError);
  py::register_exception<powercrust::Cancelled>(m, "Cancelled", error.ptr());
  pp::bind_phases(m);
  pp::bind_options(m);
  pp::bind_result(m);
  m.def("_reconstruct", &pp::run, py::arg("points"), py::arg("normals"), py::arg("options"),
        py::arg("progress"),
        "powercrust::reconstruct_with_normals(points, normals, options, progress); see "
        "powercrust.reconstruct.");
  m.def("read_points", &pp::read_points, py::arg("path"), py::arg("skip_nonfinite") = false,
        "Reads a point file (.xyz/.txt/.pts text or .ply) into an (n, 3) float64 array, as "
        "the apps do. Raises powercrust.Error naming the file (and line) on bad content.");
  m.attr("__version__") = POWERCRUST_VERSION;
}
