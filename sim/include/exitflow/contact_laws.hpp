// The contact laws that `contact.law` names. A law is a header in laws/ (a ContactLaw,
// contact_law.hpp), its #include here and its type in ContactLaws below: every path of the contacts (contacts.hpp), the
// vector kernels included (contacts_simd.hpp), is compiled for each law of the list, and the registry
// of names (contact_laws(), with Law::kName and Law::kDoc) is built from it.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <type_traits>

#include "exitflow/contact_law.hpp"
#include "exitflow/keys.hpp"
#include "exitflow/registry.hpp"

#include "exitflow/laws/helbing.hpp"
#include "exitflow/laws/hertz_mindlin.hpp"
#include "exitflow/laws/spring_dashpot.hpp"

namespace exitflow {

template <class... Laws>
struct LawList {};
// The laws, in the order `exitflow show --json` lists their names.
using ContactLaws = LawList<SpringDashpot, HelbingContact, HertzMindlin>;

// f(static_cast<Law*>(nullptr)) for the law at `index` of the list (its index in contact_laws()): the
// dispatch from the scene's law to the code compiled for its type.
template <class F, class... Laws>
void with_law(LawList<Laws...>, int index, F&& f) {
  int k = 0;
  ((k++ == index ? f(static_cast<Laws*>(nullptr)) : void()), ...);
}
template <class F>
void with_law(int index, F&& f) {
  with_law(ContactLaws{}, index, f);
}
// The index of Law in the list (-1 if it is not there).
template <class Law, class... Laws>
constexpr int index_of(LawList<Laws...>) {
  int k = 0, found = -1;
  ((std::is_same_v<Law, Laws> ? (found = k++) : k++), ...);
  return found;
}
template <class Law>
constexpr int law_index = index_of<Law>(ContactLaws{});

// A law of the registry: its factory from the scene's parameters.
struct ContactLawEntry {
  std::unique_ptr<ContactLaw> (*make)(const ContactParams& p);
};
// The laws of ContactLaws by name, in its order (contact_laws.cpp).
const Registry<ContactLawEntry>& contact_laws();
// The law of contact.law with the scene's parameters (its closed forms: time step, cross-check).
std::unique_ptr<ContactLaw> make_contact_law(const ContactParams& p);
// The keys of every law (Law::Coefficients, in the order of the list), bound to `values`, where each
// is put with its default if the scene did not set it: the scene reader's part of contact.* (keys.hpp).
void add_law_keys(std::map<std::string, double>& values, KeyTable& t);

}  // namespace exitflow
