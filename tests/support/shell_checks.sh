# What the shell tests (browser, faults, package, multihost, slurm) start with: their failure and
# the checks of root and tools. Source it after setting test_name; each check fails the test
# (exit 1, never a skip) with a message.
#   fail MESSAGE            "TEST_NAME: MESSAGE" on stderr, exit 1
#   require_root WHY        unless run as root: "needs root WHY (CI runs as root)"
#   require_tools TOOL...   each TOOL on PATH, else "TOOL is not installed"; TOOL:WHERE adds
#                           where it comes from, "TOOL (WHERE) is not installed"

fail() { echo "$test_name: $*" >&2; exit 1; }

require_root() {
  [ "$(id -u)" -eq 0 ] || fail "needs root $* (CI runs as root)"
}

require_tools() {
  local spec tool where
  for spec in "$@"; do
    tool=${spec%%:*}
    where=""
    [ "$spec" = "$tool" ] || where=" (${spec#*:})"
    command -v "$tool" > /dev/null || fail "$tool$where is not installed"
  done
}
