#include "reference/driver_model.h"

#include "util/error.h"

namespace pvtc::reference {

std::string_view to_string(FilterModel m) {
  switch (m) {
    case FilterModel::Fixed8:
      return "fixed8";
    case FilterModel::Float32:
      return "float32";
    case FilterModel::Bounds:
      return "bounds";
  }
  return "?";
}

std::string_view to_string(LayerModel m) {
  switch (m) {
    case LayerModel::NearestEven:
      return "rne";
    case LayerModel::HalfUp:
      return "half-up";
    case LayerModel::Unknown:
      return "unknown";
  }
  return "?";
}

std::string_view to_string(BlendModel m) {
  switch (m) {
    case BlendModel::Fixed8:
      return "fixed8";
    case BlendModel::Float32:
      return "float32";
    case BlendModel::Unknown:
      return "unknown";
  }
  return "?";
}

std::string_view to_string(OutputModel m) {
  switch (m) {
    case OutputModel::NearestEven:
      return "rne";
    case OutputModel::Unknown:
      return "unknown";
  }
  return "?";
}

std::string_view to_string(Fp32Model m) {
  switch (m) {
    case Fp32Model::Unfused:
      return "unfused";
    case Fp32Model::Fused:
      return "fused";
    case Fp32Model::Unknown:
      return "unknown";
  }
  return "?";
}

std::string DriverModel::describe() const {
  if (defects.empty()) return std::string(name);
  return std::string(name) + " with defect " + defects.names();
}

const DriverModel& llvmpipe_model() { return kDriverModels[0]; }

const DriverModel* find_driver_model(std::string_view name) {
  for (const auto& m : kDriverModels)
    if (m.name == name) return &m;
  return nullptr;
}

std::string driver_model_names() {
  std::string s;
  for (const auto& m : kDriverModels) s += (s.empty() ? "" : ", ") + std::string(m.name);
  return s;
}

const DriverModel& driver_model(std::string_view name) {
  if (const DriverModel* m = find_driver_model(name)) return *m;
  throw UsageError("unknown driver model '" + std::string(name) + "' (models: " + driver_model_names() + ")");
}

}  // namespace pvtc::reference
