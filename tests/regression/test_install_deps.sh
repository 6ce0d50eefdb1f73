#!/usr/bin/env bash
# Regression test for scripts/install-deps on a simulated fresh Debian machine. Stand-in
# dpkg-query, apt-get, id and sudo sit on a PATH that holds only them and a few symlinked tools
# (no /usr/bin, so a real sudo or apt-get can never be reached and nothing is installed).
# Prints one line per case, then "N passed, M failed"; exits non-zero if any case failed.
set -uo pipefail

root=$(cd "$(dirname "$0")/../.." && pwd)
script=$root/scripts/install-deps
bash_bin=$(command -v bash)
tmp=$(mktemp -d "${TMPDIR:-/tmp}/test_install_deps.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT

# The packages the script lists: the words of its pkgs=( ... ) array.
mapfile -t pkgs < <(awk '/^pkgs=\(/ {f = 1; next}
                         f && /^\)/ {exit}
                         f {for (i = 1; i <= NF && $i !~ /^#/; i++) print $i}' "$script")
absent=(gmsh python3-paraview)   # the two packages the "fresh machine" lacks

# Tools the script and the stand-ins need, symlinked into a directory of their own.
tools=$tmp/tools
mkdir -p "$tools"
for t in bash grep awk cat env sed tr head sort; do
  p=$(command -v "$t") && ln -s "$p" "$tools/$t"
done

# make_case DIR UID APT_FAIL_ON WITH_SUDO ABSENT...: stand-ins in DIR/bin, logs in DIR.
#   UID: what `id -u` prints; APT_FAIL_ON: apt-get subcommand that exits 100 ("" for none);
#   WITH_SUDO: 1 puts a sudo stand-in on PATH; ABSENT: packages dpkg-query has never heard of.
make_case() {
  local d=$1 uid=$2 fail_on=$3 with_sudo=$4
  shift 4
  mkdir -p "$d/bin"
  cat >"$d/bin/dpkg-query" <<EOF
#!$bash_bin
# dpkg-query -W [-f FORMAT] PKG...: every package is installed except the absent ones, which
# (like the real one) are named on stderr and make it exit 1 after the others are printed.
echo "\$*" >>"$d/dpkg.log"
absent=" $* "
fmt='\${Package}\t\${Version}\n'
names=()
while [ \$# -gt 0 ]; do
  case \$1 in
    -W|--show) ;;
    -f|--showformat) fmt=\$2; shift ;;
    -f=*|--showformat=*) fmt=\${1#*=} ;;
    -*) echo "dpkg-query stand-in: unsupported option \$1" >&2; exit 2 ;;
    *) names+=("\$1") ;;
  esac
  shift
done
rc=0
for p in "\${names[@]}"; do
  if [[ \$absent == *" \$p "* ]]; then
    echo "dpkg-query: no packages found matching \$p" >&2
    rc=1
    continue
  fi
  out=\${fmt//'\${Package}'/\$p}
  out=\${out//'\${binary:Package}'/\$p}
  out=\${out//'\${Status}'/install ok installed}
  out=\${out//'\${db:Status-Abbrev}'/ii }
  out=\${out//'\${Version}'/1.0-1}
  printf '%b' "\$out"
done
exit \$rc
EOF
  cat >"$d/bin/apt-get" <<EOF
#!$bash_bin
# Logs its arguments (one line) and the DEBIAN_FRONTEND it sees; fails on "$fail_on".
echo "\$*" >>"$d/apt.log"
echo "DEBIAN_FRONTEND=\${DEBIAN_FRONTEND-}" >>"$d/apt-env.log"
for a in "\$@"; do case \$a in -*) ;; *) sub=\$a; break ;; esac; done
if [ -n "$fail_on" ] && [ "\${sub-}" = "$fail_on" ]; then
  echo "E: stand-in apt-get: \$sub failed" >&2
  exit 100
fi
exit 0
EOF
  cat >"$d/bin/id" <<EOF
#!$bash_bin
[ "\$*" = "-u" ] && { echo $uid; exit 0; }
echo "id stand-in: only -u is supported" >&2; exit 2
EOF
  if [ "$with_sudo" = 1 ]; then
    cat >"$d/bin/sudo" <<EOF
#!$bash_bin
# Like sudo with env_reset: the command sees only PATH and leading VAR=value arguments.
echo "\$*" >>"$d/sudo.log"
vars=("PATH=\$PATH")
while [ \$# -gt 0 ] && [[ \$1 == [A-Za-z_]*=* ]]; do vars+=("\$1"); shift; done
exec env -i "\${vars[@]}" "\$@"
EOF
  fi
  chmod +x "$d"/bin/*
}

# run_case DIR: runs the script with a clean environment and PATH=DIR/bin:tools.
run_case() {
  local d=$1
  (cd "$d" && env -i PATH="$d/bin:$tools" HOME="$d" "$bash_bin" "$script" >"$d/out" 2>"$d/err")
  echo $? >"$d/rc"
}

# subcmd_lines LOG SUB: numbers of the apt-get log lines whose subcommand is SUB.
subcmd_lines() {
  [ -f "$1" ] || return 0
  awk -v s="$2" '{for (i = 1; i <= NF; i++) if ($i !~ /^-/) {if ($i == s) print NR; break}}' "$1"
}
# install_pkgs LOG: the package words of the first install line, sorted, space separated.
install_pkgs() {
  awk '{sub_ = ""; for (i = 1; i <= NF; i++) {
          if ($i ~ /^-[oct]$/) {i++; continue}
          if ($i ~ /^-/) continue
          if (sub_ == "") {sub_ = $i; if (sub_ != "install") break; continue}
          print $i}
        if (sub_ == "install") exit}' "$1" | sort | tr '\n' ' ' | sed 's/ $//'
}
nlines() { [ -f "$1" ] && awk 'END {print NR}' "$1" || echo 0; }

passed=0 failed=0 errs=""
err() { errs+="${errs:+; }$*"; }
report() {  # report DIR NAME
  if [ -z "$errs" ]; then
    echo "PASS $2"; passed=$((passed + 1))
  else
    echo "FAIL $2: $errs"; failed=$((failed + 1))
    for f in rc out err apt.log sudo.log; do
      [ -s "$1/$f" ] && sed "s|^|    $f: |" "$1/$f"
    done
  fi
  errs=""
}

# Sanity of the set-up itself: the package list was read and a real sudo is out of reach.
[ ${#pkgs[@]} -ge 10 ] || { echo "FAIL setup: read only ${#pkgs[@]} packages from $script"; exit 1; }
for p in "${absent[@]}"; do
  [[ " ${pkgs[*]} " == *" $p "* ]] || { echo "FAIL setup: $p not listed in $script"; exit 1; }
done
if env -i PATH="$tools" "$bash_bin" -c 'command -v sudo' >/dev/null; then
  echo "FAIL setup: a sudo is reachable from $tools"; exit 1
fi
want_install=$(printf '%s\n' "${absent[@]}" | sort | tr '\n' ' ' | sed 's/ $//')

# 1. Root, two packages unknown to dpkg-query: update, then install exactly those two.
d=$tmp/missing; make_case "$d" 0 "" 1 "${absent[@]}"; run_case "$d"
[ "$(cat "$d/rc")" = 0 ] || err "exit code $(cat "$d/rc"), want 0"
up=$(subcmd_lines "$d/apt.log" update | head -1)
in=$(subcmd_lines "$d/apt.log" install | head -1)
if [ -z "$up" ] || [ -z "$in" ]; then err "apt-get update and install not both called"
elif [ "$up" -ge "$in" ]; then err "apt-get update (line $up) not before install (line $in)"; fi
[ "$(subcmd_lines "$d/apt.log" install | awk 'END {print NR}')" = 1 ] || err "want one install call"
got=$(install_pkgs "$d/apt.log" 2>/dev/null)
[ "$got" = "$want_install" ] || err "installs '$got', want '$want_install'"
for p in "${absent[@]}"; do grep -qw -- "$p" "$d/out" || err "stdout does not name $p"; done
grep -qvx 'DEBIAN_FRONTEND=noninteractive' "$d/apt-env.log" 2>/dev/null &&
  err "apt-get ran without DEBIAN_FRONTEND=noninteractive"
[ ! -s "$d/sudo.log" ] || err "called sudo as root"
[ ! -s "$d/err" ] || err "wrote to stderr"
report "$d" "root, ${absent[*]} absent: update, then install of only those"

# 2. Everything present: one dpkg-query, the "all N packages present" line, no apt-get.
d=$tmp/present; make_case "$d" 0 "" 1; run_case "$d"
[ "$(cat "$d/rc")" = 0 ] || err "exit code $(cat "$d/rc"), want 0"
grep -qF "all ${#pkgs[@]} packages present" "$d/out" || err "no 'all ${#pkgs[@]} packages present'"
[ "$(nlines "$d/apt.log")" = 0 ] || err "called apt-get"
[ "$(nlines "$d/dpkg.log")" = 1 ] || err "called dpkg-query $(nlines "$d/dpkg.log") times, want 1"
[ ! -s "$d/sudo.log" ] || err "called sudo"
[ ! -s "$d/err" ] || err "wrote to stderr"
report "$d" "all ${#pkgs[@]} packages present: no apt-get"

# 3. Not root and no sudo anywhere on PATH: one install-deps: line on stderr naming sudo.
d=$tmp/nosudo; make_case "$d" 1000 "" 0 "${absent[@]}"; run_case "$d"
[ "$(cat "$d/rc")" != 0 ] || err "exit code 0, want non-zero"
[ "$(nlines "$d/err")" = 1 ] || err "$(nlines "$d/err") stderr lines, want 1"
grep -q '^install-deps:.*sudo' "$d/err" || err "stderr has no 'install-deps: ... sudo' line"
[ "$(nlines "$d/apt.log")" = 0 ] || err "called apt-get"
report "$d" "not root, no sudo: fails with one line naming sudo"

# 4. apt-get install fails (exit 100): non-zero exit, "install-deps: apt-get install failed".
d=$tmp/installfail; make_case "$d" 0 install 1 "${absent[@]}"; run_case "$d"
[ "$(cat "$d/rc")" != 0 ] || err "exit code 0, want non-zero"
grep -q '^install-deps: apt-get install failed' "$d/err" ||
  err "stderr has no 'install-deps: apt-get install failed' line"
report "$d" "apt-get install fails: non-zero exit and one line saying so"

# 5. apt-get update fails: non-zero exit, its own line, and no install attempted.
d=$tmp/updatefail; make_case "$d" 0 update 1 "${absent[@]}"; run_case "$d"
[ "$(cat "$d/rc")" != 0 ] || err "exit code 0, want non-zero"
grep -q '^install-deps: apt-get update failed' "$d/err" ||
  err "stderr has no 'install-deps: apt-get update failed' line"
[ -z "$(subcmd_lines "$d/apt.log" install)" ] || err "ran apt-get install after a failed update"
report "$d" "apt-get update fails: non-zero exit, no install"

# 6. Not root with sudo (which resets the environment): both apt-get calls go through sudo
#    and apt-get still sees DEBIAN_FRONTEND=noninteractive (else debconf may prompt).
d=$tmp/sudo; make_case "$d" 1000 "" 1 "${absent[@]}"; run_case "$d"
[ "$(cat "$d/rc")" = 0 ] || err "exit code $(cat "$d/rc"), want 0"
[ "$(nlines "$d/sudo.log")" = 2 ] || err "$(nlines "$d/sudo.log") sudo calls, want 2"
[ "$(install_pkgs "$d/apt.log" 2>/dev/null)" = "$want_install" ] || err "wrong install line"
if [ "$(nlines "$d/apt-env.log")" != 2 ] ||
   grep -qvx 'DEBIAN_FRONTEND=noninteractive' "$d/apt-env.log"; then
  err "apt-get under sudo did not see DEBIAN_FRONTEND=noninteractive"
fi
report "$d" "not root, with sudo: apt-get runs via sudo, non-interactive"

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
