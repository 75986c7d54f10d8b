// Material.SoftMagnetic records: the MSL 4.0 electric sheet data sets are
// registered, a netlist's `material: <record name>` sets every field of a flux
// tube's material, a mapping sets some, and an unknown record name is an error
// naming the closest records.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "core/common/error.hpp"
#include "core/model/records.hpp"
#include "core/pipeline/pipeline.hpp"

namespace causeway::components::testing {
namespace {

namespace fs = std::filesystem;
using Fields = std::map<std::string, double>;

// MSL 4.0 Modelica.Magnetic.FluxTubes.Material.SoftMagnetic.ElectricSheet.
const std::map<std::string, Fields> kElectricSheets = {
    {"M330_50A", {{"mu_i", 500}, {"B_myMax", 0.7}, {"c_a", 24000}, {"c_b", 9.38}, {"n", 9.6}}},
    {"M350_50A", {{"mu_i", 1210}, {"B_myMax", 1.16}, {"c_a", 24630}, {"c_b", 2.44}, {"n", 14}}},
    {"M530_50A", {{"mu_i", 2120}, {"B_myMax", 1.25}, {"c_a", 12400}, {"c_b", 1.6}, {"n", 13.5}}},
    {"M700_100A", {{"mu_i", 1120}, {"B_myMax", 1.2}, {"c_a", 20750}, {"c_b", 3.55}, {"n", 13.15}}},
    {"M940_100A", {{"mu_i", 680}, {"B_myMax", 1.26}, {"c_a", 17760}, {"c_b", 3.13}, {"n", 13.9}}},
};

TEST(SoftMagneticRecords, ElectricSheetsCarryTheMslCoefficients) {
  for (const auto& [sheet, expected] : kElectricSheets) {
    const model::RecordEntry* record =
        model::RecordRegistry::global().find("Material.SoftMagnetic.ElectricSheet." + sheet);
    ASSERT_NE(record, nullptr) << sheet;
    EXPECT_FALSE(record->description.empty());
    Fields fields(record->fields.begin(), record->fields.end());
    EXPECT_EQ(fields, expected) << sheet;
  }
}

// A netlist with one core of the given `material` value, written to a temp file.
class CoreNetlist : public ::testing::Test {
 protected:
  std::string write(const std::string& material_yaml) {
    path_ = fs::temp_directory_path() /
            ("causeway_magnetic_record_" + std::to_string(::getpid()) + ".yaml");
    std::ofstream out(path_);
    out << "model: RecordTest\n"
           "uses: [ElectricalMagnetic.Magnetic.FluxTubes]\n"
           "components:\n"
           "  source: {type: Sources.ConstantMagneticFlux, Phi: 1e-4}\n"
           "  core: {type: Shapes.FixedShape.Cuboid, material: "
        << material_yaml
        << "}\n"
           "  ground: {type: Basic.Ground}\n"
           "connections:\n"
           "  - [source.port_p, core.port_n, ground.port]\n"
           "  - [source.port_n, core.port_p]\n";
    return path_.string();
  }
  void TearDown() override { fs::remove(path_); }

  static Fields material_of_core(const pipeline::BuiltModel& model) {
    Fields fields;
    for (const auto& p : model.raw.parameters)
      if (p.name.rfind("core.material.", 0) == 0)
        fields[p.name.substr(std::string("core.material.").size())] = p.value;
    return fields;
  }

  fs::path path_;
};

TEST_F(CoreNetlist, RecordByFullNameSetsAllFields) {
  for (const auto& [sheet, expected] : kElectricSheets) {
    auto model = pipeline::build_model(write("Material.SoftMagnetic.ElectricSheet." + sheet), {},
                                       /*keep_raw=*/true);
    EXPECT_EQ(material_of_core(model), expected) << sheet;
  }
}

TEST_F(CoreNetlist, RecordByItsLastPartsSetsAllFields) {
  auto model = pipeline::build_model(write("ElectricSheet.M530_50A"), {}, true);
  EXPECT_EQ(material_of_core(model), kElectricSheets.at("M530_50A"));
}

TEST_F(CoreNetlist, MappingSetsTheGivenFieldsOnly) {
  auto model = pipeline::build_model(write("{mu_i: 800, n: 12}"), {}, true);
  Fields expected{{"mu_i", 800}, {"B_myMax", 1}, {"c_a", 1}, {"c_b", 1}, {"n", 12}};
  EXPECT_EQ(material_of_core(model), expected);
}

TEST_F(CoreNetlist, UnknownRecordNamesTheClosest) {
  try {
    pipeline::build_model(write("Material.SoftMagnetic.ElectricSheet.M350_60A"), {});
    FAIL() << "an unknown record was accepted";
  } catch (const ModelError& e) {
    std::string message = e.what();
    EXPECT_NE(message.find("unknown record 'Material.SoftMagnetic.ElectricSheet.M350_60A'"),
              std::string::npos)
        << message;
    EXPECT_NE(message.find("Material.SoftMagnetic.ElectricSheet.M350_50A"), std::string::npos)
        << message;
  }
}

TEST_F(CoreNetlist, UnknownFieldIsAnError) {
  EXPECT_THROW(pipeline::build_model(write("{mu_x: 800}"), {}), ModelError);
}

}  // namespace
}  // namespace causeway::components::testing
