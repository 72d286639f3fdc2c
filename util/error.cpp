#include "util/error.h"

namespace pvtc {
namespace {

std::string as_keyword(std::string_view field, std::string_view value) {
  return value.empty() ? std::string(field) : std::string(field) + "='" + std::string(value) + "'";
}

std::string spell_fields(std::string_view text, std::string (*spell)(std::string_view, std::string_view)) {
  std::string out;
  size_t at = 0;
  while (at < text.size()) {
    const size_t open = text.find('{', at), close = open == text.npos ? open : text.find('}', open);
    if (close == text.npos) break;
    out += text.substr(at, open - at);
    const std::string_view field = text.substr(open + 1, close - open - 1);
    const size_t eq = field.find('=');
    out += eq == field.npos ? spell(field, {}) : spell(field.substr(0, eq), field.substr(eq + 1));
    at = close + 1;
  }
  out += text.substr(at);
  return out;
}

}  // namespace

FieldError::FieldError(std::string text) : UsageError(spell_fields(text, as_keyword)), text_(std::move(text)) {}

std::string FieldError::spelled(std::string (*spell)(std::string_view, std::string_view)) const {
  return spell_fields(text_, spell);
}

}  // namespace pvtc
