// Material.SoftMagnetic.ElectricSheet: the electric sheets of MSL 4.0
// Modelica.Magnetic.FluxTubes.Material.SoftMagnetic.ElectricSheet, as records
// of the coefficients of mu_rApprox (mu_i, B_myMax [T], c_a, c_b, n). Values
// copied from the MSL 4.0 records; MSL's sources: sheet strips measured in an
// Epstein frame at 50 Hz, except M330_50A (a complete core after machining).
#include "core/model/records.hpp"

namespace causeway::components::material {

CAUSEWAY_RECORD("Material.SoftMagnetic.ElectricSheet.M330_50A",
                "M330-50A (1.0809) @ 50Hz, complete core: coefficients of mu_rApprox",
                {{"mu_i", 500}, {"B_myMax", 0.7}, {"c_a", 24000}, {"c_b", 9.38}, {"n", 9.6}});
CAUSEWAY_RECORD("Material.SoftMagnetic.ElectricSheet.M350_50A",
                "M350-50A (1.0810) @ 50Hz: coefficients of mu_rApprox",
                {{"mu_i", 1210}, {"B_myMax", 1.16}, {"c_a", 24630}, {"c_b", 2.44}, {"n", 14}});
CAUSEWAY_RECORD("Material.SoftMagnetic.ElectricSheet.M530_50A",
                "M530-50A (1.0813) @ 50Hz: coefficients of mu_rApprox",
                {{"mu_i", 2120}, {"B_myMax", 1.25}, {"c_a", 12400}, {"c_b", 1.6}, {"n", 13.5}});
CAUSEWAY_RECORD("Material.SoftMagnetic.ElectricSheet.M700_100A",
                "M700-100A (1.0826) @ 50Hz: coefficients of mu_rApprox",
                {{"mu_i", 1120}, {"B_myMax", 1.2}, {"c_a", 20750}, {"c_b", 3.55}, {"n", 13.15}});
CAUSEWAY_RECORD("Material.SoftMagnetic.ElectricSheet.M940_100A",
                "M940-100A @ 50Hz: coefficients of mu_rApprox",
                {{"mu_i", 680}, {"B_myMax", 1.26}, {"c_a", 17760}, {"c_b", 3.13}, {"n", 13.9}});

}  // namespace causeway::components::material
