// `solverlab lab --out DIR [--force]`: writes DIR/lab.html, the lab (lab/page/), one file
// that opens offline from file://: the wasm build's page (build/wasm/lab-page.html: the
// solvers and scenes compiled to WebAssembly, uPlot and the page's script inlined) with this
// binary's data filled in: the course's claims with their verdicts, run now (the same code
// as `solverlab claims --format json`), and the native solvers' names, so that the page says
// which ones it lacks. The page is looked for installed beside the binary
// (<prefix>/share/solverlab/lab-page.html) and then in the wasm build this binary was
// configured with (SOLVERLAB_LAB_PAGE, CMakeLists.txt); without one, exit 5 saying how to
// build it. Written into a suite's folder (out/suite), the report's lab links open it.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "cli/arguments.h"
#include "cli/commands.h"
#include "experiments/claims/claims_report.h"
#include "solvers/registry.h"
#include "support/errors.h"
#include "support/json.h"
#include "support/output_file.h"

namespace fs = std::filesystem;

namespace solverlab {

namespace {

constexpr const char* data_marker = "/*@LAB_DATA@*/";

std::vector<fs::path> page_candidates() {
  std::vector<fs::path> out;
  std::error_code error;
  const fs::path self = fs::read_symlink("/proc/self/exe", error);
  if (!error) out.push_back(self.parent_path().parent_path() / "share/solverlab/lab-page.html");
#ifdef SOLVERLAB_LAB_PAGE
  out.push_back(SOLVERLAB_LAB_PAGE);
#endif
  return out;
}

std::string read_page() {
  std::string looked;
  for (const auto& path : page_candidates()) {
    std::ifstream in(path, std::ios::binary);
    if (in) {
      std::ostringstream text;
      text << in.rdbuf();
      return text.str();
    }
    looked += (looked.empty() ? "" : ", ") + path.string();
  }
  throw EnvironmentError("lab: the lab page is not built (looked for " + looked +
                         "); build it with `bash scripts/setup.sh lab && cmake --preset wasm && "
                         "cmake --build --preset wasm`, then run solverlab lab again");
}

// The page's data: the claims with the solvers each one runs, and the native solvers.
std::string page_data() {
  std::string natives = "[";
  for (const auto& e : solver_registry()) {
    JsonObject o;
    o.text("name", e.name).text("family", e.family);
    natives += (natives.size() > 1 ? "," : "") + o.str();
  }
  natives += "]";
  JsonObject data;
  data.raw("claims", claims_json(run_claims(select_claims(""), {}))).raw("native_solvers", natives);
  std::string text = data.str(), safe;
  // Inside <script>, "</" could close the element; "<\/" is the same JSON string.
  for (size_t i = 0; i < text.size(); ++i) {
    safe += text[i];
    if (text[i] == '<' && i + 1 < text.size() && text[i + 1] == '/') safe += '\\';
  }
  return safe;
}

}  // namespace

void define_lab(CLI::App& c) {
  add_required(c, "--out", "DIR", "the folder to write lab.html into (made if missing)");
  add_switch(c, "--force", "replace an existing DIR/lab.html");
  add_examples(c, {"solverlab lab --out lab",
                   "solverlab lab --out out/suite --force"});
}

int command_lab(const Arguments& a) {
  const fs::path dir = a.required("out");
  std::error_code error;
  if (fs::exists(dir, error) && !fs::is_directory(dir, error))
    throw UsageError("lab: --out " + dir.string() + " is a file; give a folder (lab.html is written into it)");
  const std::string path = (dir / "lab.html").string();
  std::string page = read_page();  // exit 5 before any work when the wasm build is absent
  const size_t marker = page.find(data_marker);
  if (marker == std::string::npos)
    throw EnvironmentError("lab: the lab page has no data marker " + std::string(data_marker) +
                           ": rebuild it (cmake --build --preset wasm)");
  fs::create_directories(dir, error);
  if (error) throw environment_error("lab: cannot make the folder '" + dir.string() + "'", error.value());
  check_outputs("lab", {"--out"}, {path}, a.has("force"));
  OutputFile out(path);
  page.replace(marker, std::string(data_marker).size(), page_data());
  out.stream() << page;
  out.commit();
  std::cout << "wrote " << path << " (open it in a browser; it needs no network)\n";
  return 0;
}

}  // namespace solverlab
