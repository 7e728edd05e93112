#pragma once
// Bad input is reported once, clearly: what is wrong, where (file and JSON path, or plugin), how to fix.
// The CLI turns an InputError into that message and exit code 2.
#include <stdexcept>

#include <boost/config.hpp>
#include <string>

namespace wallbench {

// Visible although plugins build with hidden visibility: a plugin throws these and the host
// catches them by type.
class BOOST_SYMBOL_VISIBLE InputError : public std::runtime_error {
 public:
  InputError(std::string where, std::string what, std::string how_to_fix)
      : std::runtime_error(where + ": " + what + (how_to_fix.empty() ? "" : " (fix: " + how_to_fix + ")")),
        where_(std::move(where)),
        what_(std::move(what)),
        fix_(std::move(how_to_fix)) {}
  // Defined in libwallbench_base (the key function, base/src/errors.cpp), so the vtable has one home
  // in the lowest library; an error thrown by a plugin then stays valid after the plugin library is
  // unloaded during unwinding.
  ~InputError() override;
  const std::string& where() const { return where_; }
  const std::string& problem() const { return what_; }
  const std::string& fix() const { return fix_; }

 private:
  std::string where_, what_, fix_;
};

// A wall treatment cannot hold this container: a corner sharper than it supports, a re-entrant
// vertex, a shape it cannot fit. Bad input for this pair (exit 2), told apart so that `compare`
// shows the pair as "unsupported" rather than "failed". Thrown by the host's check of a plugin's
// declared ContainerSupport, or by a plugin's setup.
class BOOST_SYMBOL_VISIBLE UnsupportedContainer : public InputError {
 public:
  using InputError::InputError;
  ~UnsupportedContainer() override;
};

}  // namespace wallbench
