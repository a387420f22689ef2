# Sourced by the MPI test scripts: moves into a scratch folder, removed at
# exit, holding tiny.toml and the other files of tests/mpi/ named; defines
# fail().  Expects $here, the folder of the scripts.
#   source "$here/scratch.sh" NAME [FILE...]
work=$(mktemp -d "${TMPDIR:-/tmp}/pdsim-mpi-$1.XXXXXX")
trap 'rm -rf "$work"' EXIT
for f in tiny.toml "${@:2}"; do cp "$here/$f" "$work/"; done
cd "$work" || exit 1
fail() {
  echo "FAIL: $*"
  exit 1
}
