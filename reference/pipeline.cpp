#include "reference/pipeline.h"

#include <string>

#include "util/error.h"

namespace pvtc::reference {

PipelineKind pipeline_kind(const DriverModel& m) {
  if (!m.renders())
    throw UnsupportedError("the reference cannot draw frames under driver model '" + std::string(m.name) +
                           "': its filter, layer, blend, output or fp32 arithmetic is not known (" +
                           std::string(m.source) + "); compare such a driver within bounds (pvtc probe)");
  const auto combination = [&] {
    return "driver model '" + std::string(m.name) + "' has filter " + std::string(to_string(m.filter)) +
           " with blend " + std::string(to_string(m.blend));
  };
  PipelineKind k;
  if (m.filter == FilterModel::Fixed8 && m.blend == BlendModel::Fixed8)
    k = PipelineKind::Fixed8;
  else if (m.filter == FilterModel::Float32 && m.blend == BlendModel::Float32)
    k = PipelineKind::Float32;
  else
    throw UnsupportedError(combination() +
                           ": the reference draws fixed8 filter with fixed8 blend (llvmpipe) and float32 with "
                           "float32 (softpipe), no other combination");
  if (m.defects.has(DefectId::SoftpipeStaleTile3d) && k != PipelineKind::Float32)
    throw UnsupportedError(combination() + " and defect " +
                           std::string(driver_defect(DefectId::SoftpipeStaleTile3d).name) +
                           ", which is modelled on the float32 filter only");
  return k;
}

}  // namespace pvtc::reference
