#include "io/modes_writer.hpp"

#include <filesystem>

#include <nlohmann/json.hpp>

#include "io/atomic_file.hpp"
#include "io/output_error.hpp"

namespace dropgrid {

std::string modes_json(const StructuralSystem& system, const ModalResult& modes) {
  using json = nlohmann::ordered_json;
  const Model& model = system.model();
  const DofMap& dofs = system.dofs();
  json out;
  out["name"] = model.name;
  json freqs = json::array();
  for (int i = 0; i < modes.omega2.size(); ++i) freqs.push_back(modes.frequency_hz(i));
  out["frequencies_hz"] = freqs;
  out["rigid_modes"] = modes.rigid_modes;
  out["method"] = modes.method;
  json shapes = json::array();
  for (int i = 0; i < modes.omega2.size(); ++i) {
    json s;
    s["frequency_hz"] = modes.frequency_hz(i);
    for (Dof d : {Dof::w, Dof::rx, Dof::ry}) {
      json values = json::object();
      for (int n : model.output_nodes) {
        const int eq = dofs.index(n, d);
        values[std::to_string(model.nodes[n].id)] = eq >= 0 ? modes.shapes(eq, i) : 0.0;
      }
      s[std::string(dof_name(d))] = values;
    }
    shapes.push_back(s);
  }
  out["shapes"] = shapes;
  return out.dump(1) + "\n";
}

void write_modes_json(const std::string& dir, const StructuralSystem& system, const ModalResult& modes) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw OutputError(dir + ": cannot create the output folder: " + ec.message());
  write_file_atomically((std::filesystem::path(dir) / "modes.json").string(), modes_json(system, modes));
}

}  // namespace dropgrid
