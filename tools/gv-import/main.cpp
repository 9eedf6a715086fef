// gv-import: a public multi-view data set folder into a capture tree.
#include "libshared/cli.h"
#include "tools/gv-import/import.h"

int main(int argc, char** argv) {
  gv::Cli cli("gv-import",
              "Convert a multi-view data set (Middlebury *_par.txt, Tsinghua calibParams*.txt, MIT "
              "calibration/Camera*.Pmat.cal) into a capture tree: cameras.yaml, linked images, masks.");
  gv::ImportOptions o;
  std::string dataset, capture;
  auto& app = cli.app();
  app.add_option("DATASET", dataset, "Data set folder")->required();
  app.add_option("-o,--output", capture, "Capture folder to write")->required();
  app.add_option("--motion", o.motion, "Motion name (default: static, or crane for the MIT set)");
  app.add_flag("--force", o.force, "Replace a capture folder that is not empty");
  return cli.run(argc, argv, [&] {
    o.dataset = dataset;
    o.capture = capture;
    gv::import_dataset(o);
    return 0;
  });
}
