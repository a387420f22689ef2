#include "pdsim/core/errors.hpp"

namespace pdsim {

// Out-of-line destructors: the key functions that place the vtables and
// type information of the error classes in the framework library.
InputError::~InputError() = default;
PluginError::~PluginError() = default;
NumericalError::~NumericalError() = default;
OutputError::~OutputError() = default;

}  // namespace pdsim
