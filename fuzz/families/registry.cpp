#include "families/registry.h"

#include "core/error.h"
#include "families/helix.h"
#include "families/slabs.h"
#include "families/spheres.h"
#include "families/sticks.h"

namespace vo::families {

const std::vector<FamilyInfo>& registry() {
    static const std::vector<FamilyInfo> families = {slabs_family(), helix_family(),
                                                     sticks_family(), spheres_family()};
    return families;
}

const FamilyInfo* find_family(const std::string& name) {
    for (const FamilyInfo& f : registry())
        if (f.name == name) return &f;
    return nullptr;
}

std::vector<std::string> family_names() {
    std::vector<std::string> names;
    for (const FamilyInfo& f : registry()) names.push_back(f.name);
    return names;
}

std::string family_help(const FamilyInfo& family) {
    std::string s = "usage: visorder gen " + family.name +
                    " --seed N [--PARAM VALUE ...] --out MESH\n\n";
    s += family.description + "\n\nThe seed changes: " + family.seed_effect + ".\n\nParameters:\n";
    for (const ParamSpec& p : family.params) s += param_help(p) + "\n";
    return s;
}

std::string families_overview() {
    std::string s = "families:\n";
    for (const FamilyInfo& f : registry()) {
        std::string head = "  " + f.name;
        if (head.size() < 12) head.resize(12, ' ');
        s += head + f.summary + "\n";
    }
    return s;
}

Mesh generate(const std::string& family, const std::map<std::string, std::string>& params,
              uint64_t seed, const Limits& limits) {
    const FamilyInfo* f = find_family(family);
    if (!f) {
        std::string list;
        for (const std::string& n : family_names()) list += (list.empty() ? "" : ", ") + n;
        throw UsageError("gen: unknown family '" + family + "' (families: " + list + ")");
    }
    return f->make(parse_params(f->name, f->params, params), seed, limits);
}

}  // namespace vo::families
