#!/usr/bin/env bash
# The layers (issue 19): plugins build on the core library alone.
#  - No plugin source (plugins/, examples/plugins/) includes a header of the
#    run, study, compare, output or scene layers, or toml++.
#  - No public core header (the folders the SDK installs) includes one either,
#    nor toml++ or VTK.
#  - No built plugin library links VTK or the run and study libraries (ldd).
#   tests/repository/plugin_layers_test.sh SOURCE_DIR PLUGIN_DIR
set -euo pipefail
tree="$1"
plugins="$2"
cd "$tree"

above='#include *"pdsim/(run|study|compare|output|scene)/|#include *"pdsim/params/toml_params\.hpp"|#include *<toml\+\+|#include *<vtk'
libs='libvtk|libpdsim_run|libpdsim_study'
# The patterns must be able to fail.
for bad in '#include "pdsim/run/simulation.hpp"' '#include "pdsim/output/vtk_io.hpp"' '#include <toml++/toml.h>' \
           '#include "pdsim/params/toml_params.hpp"' '#include <vtkXMLUnstructuredGridWriter.h>'; do
  grep -Eq "$above" <<<"$bad" || { echo "plugin_layers: the pattern misses '$bad'" >&2; exit 1; }
done
grep -Eq "$libs" <<<"	libvtkCommonCore-9.1.so.1 => /usr/lib/libvtkCommonCore-9.1.so.1" ||
  { echo "plugin_layers: the library pattern misses libvtk" >&2; exit 1; }

status=0
core_headers=(framework/include/pdsim/{core,geometry,interfaces,kernels,lattice,materials,model,params,plugin,util})
if found="$(grep -rEn "$above" plugins examples/plugins "${core_headers[@]}" --include='*.cpp' --include='*.hpp' --exclude-dir=test |
            grep -v '^framework/include/pdsim/params/toml_params\.hpp:')"; then
  echo "plugin_layers: plugins and core headers include nothing above the core:" >&2
  echo "$found" >&2
  status=1
fi
count=0
for lib in "$plugins"/*.so; do
  count=$((count + 1))
  if linked="$(ldd "$lib" | grep -E "$libs")"; then
    echo "plugin_layers: $lib links more than the core:" >&2
    echo "$linked" >&2
    status=1
  fi
done
[ "$count" -gt 0 ] || { echo "plugin_layers: no plugin library in $plugins" >&2; exit 1; }
[ "$status" = 0 ] && echo "plugin_layers: $count plugin libraries link the core alone; no plugin or core header reaches above it"
exit "$status"
