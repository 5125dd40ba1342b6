// SPDX-License-Identifier: GPL-3.0-or-later
#include "powercrust/scan/stage.h"

namespace powercrust::scan {

const char* stage_name(Stage stage) {
  switch (stage) {
    case Stage::Reading:
      return "reading";
    case Stage::Filtering:
      return "filtering";
    case Stage::PoseSearch:
      return "pose search";
    case Stage::Surfaces:
      return "normals";
    case Stage::Pairwise:
      return "pairwise ICP";
    case Stage::Global:
      return "global alignment";
    case Stage::ResidualsBefore:
      return "residuals before";
    case Stage::ResidualsAfter:
      return "residuals after";
    case Stage::Merging:
      return "merging";
  }
  return "?";
}

}  // namespace powercrust::scan
