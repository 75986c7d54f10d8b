#pragma once
// Records: named data sets (a material, a medium, a machine's ratings) that a
// netlist gives a component by name (NETLIST.md 1.1):
//   core: {type: HollowCylinderAxialFlux, material: Material.SoftMagnetic.ElectricSheet.M350_50A}
// A component exposes a record parameter as scalar parameters with dotted
// names, one per field ("material.mu_i", "material.B_myuMax", ...); giving the
// record by name sets them all, a mapping {mu_i: 1000, ...} sets some.
//
//   CAUSEWAY_RECORD("Material.SoftMagnetic.ElectricSheet.M350_50A",
//                   "Electric sheet M350-50A (Fe-Si), MSL approximation of mu_r(B)",
//                   {{"mu_i", 500}, {"B_myuMax", 1.1}, ...});
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace causeway::model {

struct RecordEntry {
  std::string name;         // full dotted name
  std::string description;  // one line
  std::vector<std::pair<std::string, double>> fields;  // in SI units
};

class RecordRegistry {
 public:
  static RecordRegistry& global();
  void add(RecordEntry entry);
  const RecordEntry* find(const std::string& full_name) const;
  // Full names whose last parts equal `name`.
  std::vector<std::string> lookup_suffix(const std::string& name) const;
  std::vector<std::string> names() const;

 private:
  std::map<std::string, RecordEntry> records_;
};

struct RecordRegistration {
  RecordRegistration(RecordEntry entry) { RecordRegistry::global().add(std::move(entry)); }
};

}  // namespace causeway::model

#define CAUSEWAY_RECORD_CONCAT2(a, b) a##b
#define CAUSEWAY_RECORD_CONCAT(a, b) CAUSEWAY_RECORD_CONCAT2(a, b)
#define CAUSEWAY_RECORD(full_name, description, ...)                                    \
  static const ::causeway::model::RecordRegistration CAUSEWAY_RECORD_CONCAT(           \
      causeway_record_, __LINE__){::causeway::model::RecordEntry{full_name, description, \
                                                                 __VA_ARGS__}}
