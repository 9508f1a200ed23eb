// The registry of contact laws, built from the list ContactLaws (contact_laws.hpp).
#include "exitflow/contact_laws.hpp"

#include <vector>

#include "exitflow/registries.hpp"

namespace exitflow {
namespace {

template <class Law>
std::unique_ptr<ContactLaw> make(const ContactParams& p) {
  return std::make_unique<Law>(p);
}

template <class... Laws>
Registry<ContactLawEntry> registry(LawList<Laws...>) {
  return Registry<ContactLawEntry>(std::vector<Registry<ContactLawEntry>::Entry>{{Laws::kName, {make<Laws>}, Laws::kDoc}...});
}

template <class... Laws>
void add_keys(LawList<Laws...>, std::map<std::string, double>& values, KeyTable& t) {
  const auto one = [&](auto coefficients) {
    KeyTable own;
    coefficients.keys(own);
    for (Key k : own.keys) {
      double& v = values.try_emplace(k.key, *std::get<double*>(k.ptr)).first->second;
      k.ptr = &v;
      t.add(k);
    }
  };
  (one(typename Laws::Coefficients{}), ...);
}

}  // namespace

void add_law_keys(std::map<std::string, double>& values, KeyTable& t) { add_keys(ContactLaws{}, values, t); }

const Registry<ContactLawEntry>& contact_laws() {
  static const Registry<ContactLawEntry> r = registry(ContactLaws{});
  return r;
}
const Names& contact_law_names() { return contact_laws(); }

std::unique_ptr<ContactLaw> make_contact_law(const ContactParams& p) {
  return contact_laws().at(p.law, "contact law").make(p);
}

}  // namespace exitflow
