// Fuzzes the ViSP camera XML (vpXmlParserCamera's layout): loadVispCameraXml()
// (calib/visp_camera.cpp), first camera and by name.
#include "calib/calib_error.hpp"
#include "calib/visp_camera.hpp"
#include "tests/fuzz/fuzz_harness.hpp"

CELLGUARD_FUZZ_TARGET(visp_xml) {
  using namespace cellguard;
  const auto path = fuzz::scratchFile("fuzz_camera.xml", data, size);
  for (const char* name : {"", "Camera"}) {
    try {
      (void)calib::loadVispCameraXml(path, name);
    } catch (const calib::CalibrationError&) {
    }
  }
  return 0;
}
