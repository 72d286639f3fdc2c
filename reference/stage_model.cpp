#include "reference/stage_model.h"

#include "util/name_table.h"

namespace pvtc::reference {
namespace {

// Each enum's names: what reports, fails lists and `pvtc probe` print, and what the probes' cases carry.
constexpr NameEntry<FilterModel> kFilterModels[] = {
    {FilterModel::Fixed8, "fixed8"}, {FilterModel::Float32, "float32"}, {FilterModel::Bounds, "bounds"}};
constexpr NameEntry<LayerModel> kLayerModels[] = {
    {LayerModel::NearestEven, "rne"}, {LayerModel::HalfUp, "half-up"}, {LayerModel::Unknown, "unknown"}};
constexpr NameEntry<BlendModel> kBlendModels[] = {
    {BlendModel::Fixed8, "fixed8"}, {BlendModel::Float32, "float32"}, {BlendModel::Unknown, "unknown"}};
constexpr NameEntry<OutputModel> kOutputModels[] = {{OutputModel::NearestEven, "rne"},
                                                    {OutputModel::Unknown, "unknown"}};
constexpr NameEntry<Fp32Model> kFp32Models[] = {
    {Fp32Model::Unfused, "unfused"}, {Fp32Model::Fused, "fused"}, {Fp32Model::Unknown, "unknown"}};

}  // namespace

std::string_view to_string(FilterModel m) { return name_in(kFilterModels, m, "?"); }
std::string_view to_string(LayerModel m) { return name_in(kLayerModels, m, "?"); }
std::string_view to_string(BlendModel m) { return name_in(kBlendModels, m, "?"); }
std::string_view to_string(OutputModel m) { return name_in(kOutputModels, m, "?"); }
std::string_view to_string(Fp32Model m) { return name_in(kFp32Models, m, "?"); }

std::string_view to_string(const StageModel& m) {
  return std::visit([](auto v) -> std::string_view { return to_string(v); }, m);
}

}  // namespace pvtc::reference
