// `dropgrid import deck1970`: an input deck of the 1970 program as a model file
// (io/deck1970_reader.hpp, docs/deck1970.md).
#include <cstdio>
#include <filesystem>

#include "app/commands.hpp"
#include "io/atomic_file.hpp"
#include "io/deck1970_reader.hpp"
#include "io/model_reader.hpp"
#include "io/model_writer.hpp"
#include "io/printable.hpp"
#include "io/text_file.hpp"

namespace dropgrid::app {

int run_import_deck1970(const ImportArgs& args) {
  DeckImport d = import_deck1970(read_text_file(args.input, "deck"), args.input, args.structure, args.run);
  d.model.name = std::filesystem::path(args.input).stem().string();
  const std::string comment = "Imported by `dropgrid import deck1970` from " + args.input + ": structure " + std::to_string(args.structure) +
                              " of " + std::to_string(d.structures) + ", run " + std::to_string(args.run) + " of " + std::to_string(d.runs) +
                              ".\nJoints are node ids, laid out along x from the beam lengths (docs/deck1970.md).";
  const std::string yaml = model_yaml(d.model, comment);
  read_model_text(yaml, args.output);  // what is written must read back as a model
  write_file_atomically(args.output, yaml);
  for (const std::string& n : d.notes) std::printf("note: %s\n", printable(n).c_str());
  std::printf("wrote %s: %zu nodes, %zu members, %zu springs, %zu masses, %zu pads (structure %d of %d, run %d of %d)\n",
              printable(args.output).c_str(), d.model.nodes.size(), d.model.members.size(), d.model.springs.size(), d.model.masses.size(),
              d.model.cushions.size(), args.structure, d.structures, args.run, d.runs);
  return 0;
}

}  // namespace dropgrid::app
