// SPDX-License-Identifier: GPL-3.0-or-later
#include "powercrust/report/html_report.h"

#include <fstream>

#include "embedded_assets.h"
#include "page_data.h"
#include "powercrust/error.h"
#include "powercrust/mesh/atomic_file.h"

namespace powercrust::report {
namespace {

// Replaces the one slot @PC_NAME@ of the template by text.
void fill(std::string& page, const std::string& slot, const std::string& text) {
  const std::size_t at = page.find(slot);
  if (at == std::string::npos) throw Error("report template lacks " + slot);
  page.replace(at, slot.size(), text);
}

std::string html_escaped(const std::string& text) {
  std::string out;
  for (const char c : text) {
    if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '&') out += "&amp;";
    else out += c;
  }
  return out;
}

}  // namespace

std::string html_report(const Result& result, const mesh::PolyMesh& crust,
                        const ReportContent& content) {
  std::string page = internal::kPageTemplate;
  // Slots filled from the last to the first: the text before each slot is
  // then still the template's own, so no inserted text is taken for a slot.
  fill(page, "@PC_APP@", internal::kPageScript);
  fill(page, "@PC_THREE@", internal::kThreeScript);
  fill(page, "@PC_DATA@", internal::page_data_json(result, crust, content));
  fill(page, "@PC_STYLE@", internal::kPageStyle);
  fill(page, "@PC_TITLE@", html_escaped(content.title));
  return page;
}

void write_html_report(const Result& result, const mesh::PolyMesh& crust,
                       const ReportContent& content, const std::string& path) {
  const std::string page = html_report(result, crust, content);
  mesh::AtomicFile file(path);
  std::ofstream out(file.temp_path(), std::ios::binary);
  out.write(page.data(), std::streamsize(page.size()));
  out.close();
  if (!out) throw Error("cannot write " + path + ": write failed (disk full?)");
  file.commit();
}

void write_html_report(const Result& result, const ReportContent& content,
                       const std::string& path) {
  write_html_report(result, mesh::crust_mesh(result), content, path);
}

}  // namespace powercrust::report
