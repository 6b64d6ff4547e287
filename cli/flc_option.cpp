#include "flc_option.hpp"

#include "fsmc/core/errors.hpp"
#include "fsmc/io/fuzzy_interchange.hpp"

namespace fsmc::cli {

std::shared_ptr<const fuzzy::MamdaniRuleBase> load_flc(const std::string& file, ControllerKind kind) {
  if (kind != ControllerKind::fuzzy)
    throw InputError("--flc: a rule base is the fuzzy controller's switching law, not the " +
                     std::string(to_string(kind)) + " controller's (use --controller fuzzy)");
  return std::make_shared<const fuzzy::MamdaniRuleBase>(io::load_rule_base(file));
}

}  // namespace fsmc::cli
