#include "io/calculix_sections.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>

#include "core/error.hpp"
#include "core/model/member_properties.hpp"
#include "core/number_text.hpp"

namespace dropgrid {
namespace {

constexpr double kKappa = 5.0 / 6.0;      // shear coefficient of a rectangle
constexpr double kShearTarget = 1e-2;     // the Timoshenko parameter the sections are made for
constexpr double kNu = 0;                 // the equivalent bricks' Poisson ratio (with nu > 0 ccx's frames are stiffer at their joints: 11 % at 0.3)

// St Venant's torsion constant of a b x h rectangle over its I = b h³ / 12 (bending about the
// b side): Roark's J = beta s t³ (s the long side, t the short, beta = 1/3 - 0.21 (t/s)
// (1 - (t/s)⁴ / 12)). Increasing in the aspect a = b / h, from 0 to 4.
double torsion_ratio(double a) {
  auto beta = [](double q) { return 1.0 / 3.0 - 0.21 * q * (1 - std::pow(q, 4) / 12); };  // q = short / long
  if (a >= 1) return 12 * beta(1 / a);     // J = beta b h³
  return 12 * beta(a) * a * a;             // J = beta h b³
}

// A shape ccx has (rectangle, tube, pipe) as that section of the material, where the model's EI
// and GJ are the shape's own; otherwise nothing.
std::optional<CalculixSection> native_section(const Model& m, const Section& sec, const std::string& key, std::vector<std::string>& notes) {
  if (sec.shape.empty() || !sec.shape_rigidities || sec.material < 0) return std::nullopt;
  const Material& mat = m.materials[static_cast<std::size_t>(sec.material)];
  const ShapeDimensions& d = sec.dims;
  CalculixSection e;
  e.E = mat.E;
  e.nu = mat.G ? mat.E / (2 * *mat.G) - 1 : kNu;
  e.area = sec.A.value_or(0);
  double kappa = 0;
  if (sec.shape == "rectangle") {
    e.data = {d.width, d.height}, kappa = 5.0 / 6.0;
  } else if (sec.shape == "tube") {
    e.type = "BOX", e.data = {d.width, d.height, d.wall, d.wall, d.wall, d.wall};
    kappa = 2 * (d.height - d.wall) * d.wall / e.area;  // the webs carry the shear
  } else if (sec.shape == "pipe") {
    e.type = "PIPE", e.data = {d.diameter / 2, d.wall}, kappa = 0.5;  // a thin ring
  } else {
    notes.push_back(key + ": CalculiX has no " + sec.shape + " section: its equivalent rectangle");
    return std::nullopt;
  }
  if (!(e.nu > -1 && e.nu < 0.5)) {
    notes.push_back(key + ": E / (2 G) - 1 = " + short_number(e.nu, 4) + " is no Poisson ratio: its equivalent rectangle");
    return std::nullopt;
  }
  e.phi_l2 = 24 * (1 + e.nu) * sec.EI / mat.E / (kappa * e.area);
  return e;
}

std::string section_note(const std::string& key, const CalculixSection& e, const std::string& what) {
  std::ostringstream t;
  t << key << ": SECTION=" << e.type << " ";
  for (std::size_t i = 0; i < e.data.size(); ++i) t << (i ? "," : "") << short_number(e.data[i], 6);
  t << ", E = " << short_number(e.E, 6) << ", nu = " << short_number(e.nu, 6) << " (" << what << ")";
  return t.str();
}

}  // namespace

std::vector<CalculixSection> calculix_sections(const Model& m, bool on_x_line, bool native, std::vector<std::string>& notes,
                                               bool& hold_twist) {
  std::vector<double> shortest(m.sections.size(), 1e300);
  for (const Member& mem : m.members) shortest[static_cast<std::size_t>(mem.section)] = std::min(shortest[static_cast<std::size_t>(mem.section)], member_length(m, mem));
  std::vector<CalculixSection> exported(m.sections.size());
  for (std::size_t s = 0; s < m.sections.size(); ++s) {
    if (shortest[s] >= 1e300) continue;
    const Section& sec = m.sections[s];
    const std::string key = "sections." + sec.name;
    if (!(sec.EI > 0)) throw ModelError(key, "no bending stiffness to export");
    if (shortest[s] <= 0) throw ModelError(key, "a member of zero length");
    if (native)
      if (std::optional<CalculixSection> own = native_section(m, sec, key, notes)) {
        exported[s] = *own;
        notes.push_back(section_note(key, *own, "the shape's own"));
        continue;
      }
    CalculixSection& r = exported[s];
    double ratio = 1;  // J_rect / I_rect
    if (sec.GJ > 0) {
      const double gj_over_ei = sec.GJ / sec.EI;
      double want = 2 * (1 + r.nu) * gj_over_ei;
      if (want > 3.95) {  // beyond the thinnest wide strip: a smaller Poisson ratio stiffens the shear
        r.nu = 3.95 / (2 * gj_over_ei) - 1;
        if (r.nu < -0.45)
          throw ModelError(key, "GJ / EI = " + short_number(gj_over_ei, 4) + ": a CalculiX rectangle twists at most 3.6 times as stiffly as it bends");
        want = 3.95;
      }
      double lo = 1e-5, hi = 1e5;  // the aspect b / h whose torsion ratio is `want`
      for (int it = 0; it < 200; ++it) {
        const double mid = std::sqrt(lo * hi);
        (torsion_ratio(mid) < want ? lo : hi) = mid;
      }
      ratio = std::sqrt(lo * hi);
    } else {
      if (!on_x_line)
        throw ModelError(key, "no torsional stiffness (GJ = 0): a CalculiX beam always twists, and the export holds the twist only "
                         "for a model on one line along x");
      r.torsion = false;
      hold_twist = true;
    }
    // Depth from the Timoshenko parameter wanted on the shortest member: phi = 2 (1 + nu) h² / (kappa L²).
    const double h = shortest[s] * std::sqrt(kShearTarget * kKappa / (2 * (1 + r.nu))), b = ratio * h;
    r.data = {b, h};
    r.E = sec.EI / (b * std::pow(h, 3) / 12);
    r.area = b * h;
    r.phi_l2 = 2 * (1 + r.nu) * h * h / kKappa;
    notes.push_back(section_note(key, r, r.torsion ? "equivalent rectangle: EI and GJ as the model's" : "equivalent rectangle: EI as the model's, its twist held"));
  }
  return exported;
}


}  // namespace dropgrid
