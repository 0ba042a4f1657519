#!/usr/bin/env bash
# The Debian package, installed into a scratch root and run from there alone: cpack builds it
# from this build tree; its Depends are checked to be dpkg-shlibdeps' (the libraries the programs
# link); dpkg -x unpacks it without a chroot; then, in a private mount namespace where the source
# tree and the build tree are hidden under empty tmpfs mounts, the installed crashsweep runs the
# smoke job from another directory on its installed data, and the installed systemd units pass
# systemd-analyze verify in that root. Everything it made is removed at the end.
#   package_test.sh SOURCE_DIR BUILD_DIR DOMAIN
set -euo pipefail
source_dir=$(cd "$1" && pwd)
build_dir=$(cd "$2" && pwd)
domain=$3
test_name=package_test
source "$(dirname "$0")/../support/shell_checks.sh"

require_root "to hide the trees in a private mount namespace"
require_tools cpack dpkg-deb dpkg-shlibdeps unshare systemd-analyze
# outside both trees, so that hiding them leaves it in view
scratch=$(mktemp -d /tmp/crashsweep-package.XXXXXX)
trap 'rm -rf "$scratch"' EXIT

cpack --config "$build_dir/CPackConfig.cmake" -B "$scratch/cpack" > "$scratch/cpack.log" 2>&1 ||
  { cat "$scratch/cpack.log" >&2; fail "cpack failed"; }
deb=$(ls "$scratch"/cpack/crashsweep_*.deb)
echo "package: $(basename "$deb"), $(stat -c %s "$deb") bytes"

# Depends by shlibdeps: the physics, transport, numerics, store and crypto libraries are there
depends=$(dpkg-deb -f "$deb" Depends)
echo "Depends: $depends"
for library in libode libddsc libsundials-cvode libsqlite3 libssl3 libstdc++6; do
  grep -q "$library" <<< "$depends" || fail "Depends lacks $library: $depends"
done

root=$scratch/root
dpkg -x "$deb" "$root"
for file in usr/bin/crashsweep usr/bin/crashsweep-coordinator usr/bin/crashsweep-worker \
    usr/share/crashsweep/model/body_50th_male.toml usr/share/crashsweep/model/planar/ride_model.toml \
    usr/share/crashsweep/jobs/smoke.toml usr/share/crashsweep/cyclonedds/unicast.xml \
    usr/share/bash-completion/completions/crashsweep \
    usr/lib/systemd/system/crashsweep-coordinator.service \
    usr/lib/systemd/system/crashsweep-worker@.service; do
  [ -e "$root/$file" ] || fail "the package has no /$file"
done
# the data installed are the source's, byte for byte
diff -r "$source_dir/common/sim/data" "$root/usr/share/crashsweep/model" -x planar > /dev/null ||
  fail "the installed model data differ from common/sim/data"

# the units, verified in the scratch root against systemd's own units (copied in beside them)
cp -an /usr/lib/systemd/system/. "$root/usr/lib/systemd/system/"
verify=$(systemd-analyze verify --root="$root" /usr/lib/systemd/system/crashsweep-coordinator.service \
  /usr/lib/systemd/system/crashsweep-worker@4.service 2>&1) || fail "systemd-analyze verify: $verify"
[ -z "$verify" ] || fail "systemd-analyze verify warns: $verify"
echo "systemd-analyze verify: both units clean"

# the build tree's own answer to the smoke job, to compare the installed one with
mkdir -p "$scratch/built" "$scratch/elsewhere"
(cd "$scratch/built" && "$build_dir/bin/crashsweep" run "$source_dir/jobs/smoke.toml" --workers 2 \
  --store smoke.db --domain "$domain" --format csv > run.csv 2> run.err) ||
  { cat "$scratch/built/run.err" >&2; fail "the build tree's run failed"; }

export ROOT=$root SOURCE_DIR=$source_dir BUILD_DIR=$build_dir DOMAIN=$domain WORK=$scratch/elsewhere
unset CRASHSWEEP_DATA_DIR
unshare -m --propagation private bash -euo pipefail -c '
  # the trees out of reach: an empty tmpfs over each, in this namespace only (the build tree
  # first: it may sit inside the source tree)
  mount -t tmpfs -o size=1m crashsweep-hidden "$BUILD_DIR"
  mount -t tmpfs -o size=1m crashsweep-hidden "$SOURCE_DIR"
  [ -z "$(ls -A "$SOURCE_DIR")" ] && ! [ -e "$BUILD_DIR/bin" ]
  cd "$WORK"
  cp "$ROOT/usr/share/crashsweep/jobs/smoke.toml" .
  set +e
  "$ROOT/usr/bin/crashsweep" run smoke.toml --workers 2 --store smoke.db --domain "$DOMAIN" \
    --format csv > run.csv 2> run.err
  echo $? > run.code
  "$ROOT/usr/bin/crashsweep" simulate --scenario head-drop --format json > drop.json 2> drop.err
  echo $? > drop.code
'
code=$(cat "$scratch/elsewhere/run.code")
[ "$code" -eq 0 ] ||
  { cat "$scratch/elsewhere/run.err" "$scratch/elsewhere/smoke.db.log" >&2; fail "the installed run exited $code"; }
rows=$(($(wc -l < "$scratch/elsewhere/run.csv") - 1))
echo "installed run, trees hidden: exit 0, $rows result rows"
# smoke.toml: two speeds by two orientations
[ "$rows" -eq 4 ] || fail "the installed run gave $rows rows, not the smoke job's 4"
cmp -s "$scratch/built/run.csv" "$scratch/elsewhere/run.csv" ||
  { diff "$scratch/built/run.csv" "$scratch/elsewhere/run.csv" >&2; fail "the installed results differ from the build tree's"; }
echo "installed results: identical to the build tree's"
grep -q '"status": "ok"' "$scratch/elsewhere/drop.json" ||
  { cat "$scratch/elsewhere/drop.err" >&2; fail "the installed simulate did not run a head drop"; }
echo "package_test: ok"
