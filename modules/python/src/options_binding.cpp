// SPDX-License-Identifier: GPL-3.0-or-later
// powercrust.Options: every field of powercrust::Options, by the same name.
// Their meaning is documented once, in modules/core/include/powercrust/
// options.h; the docstrings only say what each is.
#include <pybind11/pybind11.h>

#include <string>

#include "powercrust/error.h"
#include "powercrust/options.h"

namespace py = pybind11;

namespace powercrust::python {

void bind_options(py::module_& m) {
  py::class_<Options>(m, "Options",
                      "All parameters of the algorithm (powercrust/options.h). "
                      "powercrust.reconstruct takes each field as a keyword.")
      .def(py::init<>())
      .def_readwrite("box_scale", &Options::box_scale, "Box corners: this x the bounding box (> 1).")
      .def_readwrite("deep_intersection_cos", &Options::deep_intersection_cos,
                     "Deep intersection of polar balls: -cos(alpha) above this, [0, 1).")
      .def_readwrite("pole_thinning", &Options::pole_thinning,
                     "Drop balls a larger one stands in for, [0, 1]; 0 keeps all.")
      .def_readwrite("noise_auto", &Options::noise_auto,
                     "Measure the noise and add the handling it calls for (Result.noise).")
      .def_readwrite("noise_lambda", &Options::noise_lambda, "§6.1 skinnyness test lambda; 0 off.")
      .def_readwrite("outlier_factor", &Options::outlier_factor, "Outlier removal factor; 0 off.")
      .def_readwrite("smoothing_neighbors", &Options::smoothing_neighbors,
                     "Jet smoothing neighbours; 0 off, else 6-1000.")
      .def_readwrite("smoothing_rounds", &Options::smoothing_rounds, "Jet smoothing rounds, 1-20.")
      .def_readwrite("sharp_corners", &Options::sharp_corners, "§6.2 sharp corners.")
      .def_readwrite("hole_factor", &Options::hole_factor, "§7.1 intentional holes; 0 off.")
      .def_readwrite("hole_intersection_cos", &Options::hole_intersection_cos,
                     "§7.1 hole test threshold, (-1, 1).")
      .def_readwrite("offset", &Options::offset, "§7.2 signed offset distance.")
      .def_readwrite("simplify_epsilon", &Options::simplify_epsilon,
                     "§7.3 medial axis simplification epsilon; 0 off.")
      .def_readwrite("simplify_delta", &Options::simplify_delta, "§7.3 redundancy delta.")
      .def_readwrite("settle_labels", &Options::settle_labels,
                     "Let each pole take the label its neighbours vote for after Fig. 8.")
      .def_readwrite("handle_factor", &Options::handle_factor, "Small handle removal; 0 off.")
      .def_readwrite("min_component_volume", &Options::min_component_volume,
                     "Remove pieces below this x the largest piece's volume, [0, 1).")
      .def_readwrite("keep_voids", &Options::keep_voids, "Keep enclosed voids.")
      .def_readwrite("locate_handles", &Options::locate_handles,
                     "Find where each kept handle and tunnel is thinnest (Result.handles).")
      .def_readwrite("repair_self_intersections", &Options::repair_self_intersections,
                     "Repair crossing or touching triangles of the written crust.")
      .def_readwrite("weld_tolerance", &Options::weld_tolerance,
                     "Weld crust vertices closer than this x the diagonal, [0, 1e-3].")
      .def_readwrite("threads", &Options::threads, "Noise-handling threads; 0 = all.")
      .def_property(
          "normal_use", [](const Options& o) { return std::string(normal_use_name(o.normal_use)); },
          [](Options& o, const std::string& use) { o.normal_use = normal_use_from_name(use); },
          "Oriented normals given to reconstruct: 'auto' (checked), 'on', 'off'.")
      .def_readwrite("normal_agreement", &Options::normal_agreement,
                     "Auto uses normals agreeing this often with Fig. 8, (0.5, 1].")
      .def("validate", [](const Options& o) { validate(o); },
           "Raises powercrust.Error naming the first field out of its range.")
      .def("enable_noise_handling", &enable_noise_handling, py::arg("lam") = 0.2,
           "The measured noise handling: the test with lambda, outliers 4, smoothing 48; noise_auto off.");
}

}  // namespace powercrust::python
