#include "reference/driver_defect.h"

namespace pvtc::reference {

const DriverDefect* find_defect(std::string_view name) {
  for (const auto& d : kDriverDefects)
    if (d.name == name) return &d;
  return nullptr;
}

bool DefectSet::reaches(Format f) const {
  bool any = false;
  for_each([&](const DriverDefect& d) { any = any || (f == Format::Raw ? d.raw_frames : d.array_frames); });
  return any;
}

std::string DefectSet::names() const {
  std::string s;
  for_each([&](const DriverDefect& d) { s += (s.empty() ? "" : ", ") + std::string(d.name); });
  return s;
}

}  // namespace pvtc::reference
