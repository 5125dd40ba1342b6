# SPDX-License-Identifier: GPL-3.0-or-later
# modules/report: a self-contained HTML report of a run (three.js viewer of
# the crust, the medial axis and the samples, with what the run changed and
# its summary) and a PNG snapshot of it through headless Chromium. Depends on
# core and mesh only; its headers pull in neither CGAL nor PCL.
set(report_assets
  "web/report.html|kPageTemplate"
  "web/report.css|kPageStyle"
  "web/report.js|kPageScript"
  "vendor/three/three-orbit.min.js|kThreeScript")
set(report_generated)
foreach(asset ${report_assets})
  string(REPLACE "|" ";" parts "${asset}")
  list(GET parts 0 file)
  list(GET parts 1 symbol)
  set(output ${CMAKE_CURRENT_BINARY_DIR}/embedded_${symbol}.cpp)
  add_custom_command(OUTPUT ${output}
    COMMAND ${CMAKE_COMMAND} -DINPUT=${CMAKE_CURRENT_SOURCE_DIR}/${file} -DOUTPUT=${output}
            -DSYMBOL=${symbol} -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_text.cmake
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${file} ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_text.cmake
    COMMENT "Embedding ${file}")
  list(APPEND report_generated ${output})
endforeach()

powercrust_module_library(report
  src/base64.cpp
  src/json_text.cpp
  src/page_mesh.cpp
  src/vertex_clustering.cpp
  src/page_markers.cpp
  src/run_summary_rows.cpp
  src/page_data.cpp
  src/html_report.cpp
  src/chromium.cpp
  src/snapshot.cpp
  src/worst_points.cpp
  ${report_generated}
)
# CGAL only for the kd-tree in src/worst_points.cpp: private.
target_link_libraries(powercrust_report PUBLIC PowerCrust::core PowerCrust::mesh PRIVATE powercrust_cgal)
