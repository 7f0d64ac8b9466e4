#include "imutk/noise/terms.hpp"

#include <bit>
#include <cctype>

#include "imutk/core/error.hpp"
#include "imutk/noise/term_entries.hpp"

namespace imutk::noise {

const std::array<TermInfo, term_count>& term_table() {
  static const std::array<TermInfo, term_count> table = []<std::size_t... I>(std::index_sequence<I...>) {
    static_assert(((static_cast<std::size_t>(std::tuple_element_t<I, TermEntries>::id) == I) && ...),
                  "TermEntries must list the entries in Term order");
    return std::array<TermInfo, term_count>{std::tuple_element_t<I, TermEntries>::info()...};
  }(std::make_index_sequence<term_count>{});
  return table;
}

const TermInfo& info(Term term) { return term_table()[static_cast<std::size_t>(term)]; }

std::string_view to_string(Term term) { return info(term).name; }

std::optional<Term> term_named(std::string_view name) {
  for (const TermInfo& entry : term_table())
    if (name == entry.name || (!entry.legacy_name.empty() && name == entry.legacy_name)) return entry.id;
  return std::nullopt;
}

std::string units_text(UnitRule rule, const std::string& u) {
  switch (rule) {
    case UnitRule::u_s: return u + "*s";
    case UnitRule::u_sqrt_s: return u + "*sqrt(s)";
    case UnitRule::u: return u;
    case UnitRule::u_per_sqrt_s: return u + "/sqrt(s)";
    case UnitRule::u_per_s: return u + "/s";
    case UnitRule::seconds: return "s";
    case UnitRule::hertz: return "Hz";
  }
  return u;
}

std::string native_units(Term term, const std::string& u, std::size_t parameter) {
  return units_text(info(term).parameters.at(parameter).units, u);
}

TermSet::TermSet() : TermSet(power_law()) {}

TermSet TermSet::power_law() {
  TermSet set = none();
  for (const TermInfo& entry : term_table())
    if (entry.power_law_set) set.insert(entry.id);
  return set;
}

int TermSet::size() const { return std::popcount(bits_); }

std::string term_names(std::string_view separator) {
  std::string text;
  for (const TermInfo& entry : term_table()) {
    if (!text.empty()) text += separator;
    text += entry.name;
  }
  return text;
}

TermSet parse_terms(std::string_view text) {
  TermSet terms = TermSet::none();
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t end = text.find(',', start);
    if (end == std::string_view::npos) end = text.size();
    std::string name;
    for (char c : text.substr(start, end - start))
      if (!std::isspace(static_cast<unsigned char>(c))) name += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    bool known = false;
    for (const TermInfo& entry : term_table())
      if (name == entry.name) {
        terms.insert(entry.id);
        known = true;
      }
    if (!known) throw UsageError("unknown noise term '" + name + "' (expected a list of " + term_names(", ") + ")");
    start = end + 1;
  }
  for (const TermInfo& entry : term_table())
    if (entry.shapes && terms.contains(entry.id) && !terms.contains(*entry.shapes)) {
      const TermInfo& shaped = info(*entry.shapes);
      throw UsageError("noise term " + std::string(entry.name) + " (" + std::string(entry.description) + ") shapes " +
                       std::string(shaped.description) + " " + std::string(shaped.name) + ": it needs " +
                       std::string(shaped.name));
    }
  return terms;
}

TermChoice parse_term_choice(std::string_view text) {
  TermChoice choice;
  std::string rest;
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t end = text.find(',', start);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view item = text.substr(start, end - start);
    std::string name;
    for (char c : item)
      if (!std::isspace(static_cast<unsigned char>(c))) name += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    if (name == sinusoid_term_name) {
      choice.sinusoids = true;
    } else {
      if (!rest.empty()) rest += ',';
      rest += item;
    }
    start = end + 1;
  }
  if (choice.sinusoids && rest.empty())
    throw UsageError("noise term SIN (the spectrum's lines) needs other terms beside it, e.g. N,B,K,SIN");
  choice.terms = parse_terms(rest);
  return choice;
}

std::string to_string(TermSet terms) {
  std::string text;
  for (const TermInfo& entry : term_table())
    if (terms.contains(entry.id)) {
      if (!text.empty()) text += ',';
      text += entry.name;
    }
  return text;
}

}  // namespace imutk::noise
