# The component library, one folder per package of NETLIST.md section 2. An
# OBJECT library so every registration in it is linked, referenced or not.
add_library(causeway_components OBJECT
  ElectricalMagnetic/Analog/Basic/Ground.cpp
  ElectricalMagnetic/Analog/Basic/Resistor.cpp
  ElectricalMagnetic/Analog/Basic/Conductor.cpp
  ElectricalMagnetic/Analog/Basic/Capacitor.cpp
  ElectricalMagnetic/Analog/Basic/Inductor.cpp
  ElectricalMagnetic/Analog/Sources/ConstantVoltage.cpp
  ElectricalMagnetic/Analog/Sources/StepVoltage.cpp
  ElectricalMagnetic/Analog/Sources/SineVoltage.cpp
  ElectricalMagnetic/Analog/Sources/ConstantCurrent.cpp
  ElectricalMagnetic/Analog/Sensors/VoltageSensor.cpp
  ElectricalMagnetic/Analog/Sensors/CurrentSensor.cpp
  Blocks/Sources/Constant.cpp
  Blocks/Sources/Step.cpp
  Blocks/Sources/Sine.cpp
  Blocks/Math/Gain.cpp)
target_include_directories(causeway_components PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(causeway_components PRIVATE ${CAUSEWAY_WARNINGS})
target_link_libraries(causeway_components PUBLIC causeway_domains causeway_model)
