// export-model: the model file of a training run, ready to ship (data/models/): float16 tensors,
// the run's training config and a provenance note inside (train/model_export.hpp).
//   export-model --run runs/align --out data/models/align.safetensors --note "..."
#include <CLI/CLI.hpp>

#include "dancepro/io/tool.hpp"
#include "dancepro/train/model_export.hpp"

int main(int argc, char** argv) {
  CLI::App app{"Copy a training run's model.safetensors for shipping: float16 weights (the networks load "
               "them into float32), the run's config.yaml and a provenance note in the metadata."};
  dancepro::train::ModelExport request;
  bool float32 = false;
  app.add_option("--run", request.run, "the run directory")->required();
  app.add_option("--out", request.out, "the model file to write")->required();
  app.add_option("--note", request.note, "how the model was trained, its validation metrics");
  app.add_flag("--float32", float32, "keep float32 weights");
  return dancepro::io::run_tool(app, argc, argv, [&] {
    request.float16 = !float32;
    dancepro::train::export_model(request);
    return 0;
  });
}
