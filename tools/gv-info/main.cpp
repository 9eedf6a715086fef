// gv-info FILE... [--json]: what gv files hold. Each bad file gets its own error line; the good ones are
// still described, and the status is 1 when any file was bad.
#include "tools/gv-info/info.h"

#include "libshared/cli.h"
#include "libshared/error.h"

#include <iostream>

namespace {

struct Options {
  std::vector<std::string> files;
  bool json = false;
};

int describe(const Options& o) {
  int status = 0;
  nlohmann::ordered_json all = nlohmann::ordered_json::array();
  bool first = true;
  for (auto& file : o.files) {
    try {
      auto description = gv::describe_file(file);
      if (o.json) {
        nlohmann::ordered_json entry = {{"file", file}};
        entry.update(description);
        all.push_back(entry);
      } else {
        std::cout << (first ? "" : "\n") << gv::info_text(file, description);
        first = false;
      }
    } catch (const std::exception& e) {
      std::cerr << gv::tool_name() << ": " << e.what() << "\n";
      status = 1;
    }
  }
  if (o.json && !all.empty()) std::cout << all.dump(2) << "\n";
  return status;
}

} // namespace

int main(int argc, char** argv) {
  gv::Cli cli("gv-info", "Describe gv files: rigs, meshes, volumes, geometry images and videos, motion graphs");
  Options o;
  cli.app().add_option("FILE", o.files, "Files to describe")->required();
  cli.app().add_flag("--json", o.json, "Write one JSON array of descriptions instead of text");
  return cli.run(argc, argv, [&] { return describe(o); });
}
