#include "reference/driver_defect.h"

namespace pvtc::reference {

const DriverDefect* find_defect(std::string_view name) {
  for (const auto& d : kDriverDefects)
    if (d.name == name) return &d;
  return nullptr;
}

DefectSet all_defects() {
  DefectSet s;
  for (const DriverDefect& d : kDriverDefects) s.add(d.id);
  return s;
}

DefectSet DefectSet::reaching(Format f) const {
  DefectSet s;
  for_each([&](const DriverDefect& d) {
    if (f == Format::Raw ? d.raw_frames : d.array_frames) s.add(d.id);
  });
  return s;
}

DefectSet DefectSet::measured_by(std::string_view probe) const {
  DefectSet s;
  for_each([&](const DriverDefect& d) {
    if (d.probe == probe) s.add(d.id);
  });
  return s;
}

std::string DefectSet::names() const {
  std::string s;
  for_each([&](const DriverDefect& d) { s += (s.empty() ? "" : ", ") + std::string(d.name); });
  return s;
}

}  // namespace pvtc::reference
