// InputError's key function. It lives in the lowest library of the stack (base, which geometry,
// the core and every plugin link) so that its vtable has one home: geometry throws it too, and an
// error thrown by a plugin stays valid after that plugin is unloaded during unwinding.
#include "wallbench/errors.hpp"

namespace wallbench {
InputError::~InputError() = default;
UnsupportedContainer::~UnsupportedContainer() = default;
}  // namespace wallbench
