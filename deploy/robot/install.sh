#!/usr/bin/env bash
# Installs the robot side of naoloop into a target root: the robot's file system mounted or staged
# on this machine (then copied to the robot with rsync), or a temporary directory standing in for it.
#
#   deploy/robot/install.sh --target ROOT [--robot-id ID] [--profile lan|loopback|discovery-client]
#       [--domain N] [--backend lola|sim] [--player N] [--team N] [--build-dir DIR] [--home /home/nao]
#       [--libs bundle|none] [--robot-glibc X.Y] [--dry-run]
#
# What it writes under ROOT (HOME = /home/nao unless --home):
#   HOME/naoloop/bin/       naoloop-sensing, naoloop-marker-detection, naoloop-stability, naoloop-team
#                           (and the naoloop tool when built), mode 0755
#   HOME/naoloop/lib/       --libs bundle (default): every library ldd resolves for them except the C
#                           library's own (libc, libm, libpthread, libdl, librt, ld-linux), mode 0644
#   HOME/naoloop/config/    the project's config/ directory (NAOLOOP_CONFIG_DIR of the units)
#   HOME/.config/systemd/user/naoloop-*.service   the user units (deploy/robot/units), mode 0644
#   HOME/.config/naoloop/robot.env                robot id, DDS profile, ...; an existing file is kept
#                                                 unless --robot-id or --profile is given
# Checks first: every binary exists, ldd finds every library it needs (a missing one is named and
# nothing is installed), the newest GLIBC_ symbol version any installed file needs (compared with
# --robot-glibc when given). --dry-run prints what would be done and writes nothing.
# Exit codes: 0 done, 1 a check failed (missing binary or library, glibc too new), 2 bad usage.
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
source_dir=$(cd "$here/../.." && pwd)

target="" robot_id="" profile="" domain=0 backend=lola player=1 team=1
build_dir="$source_dir/build" home=/home/nao libs=bundle robot_glibc="" dry_run=0
binaries=(naoloop-sensing naoloop-marker-detection naoloop-stability naoloop-team)
optional_binaries=(naoloop)
# The C library's own files: the robot has them (and they must match its kernel and loader).
system_libs='^(linux-vdso|ld-linux|libc|libm|libpthread|libdl|librt|libresolv|libutil)\.so'

usage() { sed -n '5,8p' "$0" | sed 's/^# \{0,1\}//' >&2; }
bad_usage() {
  echo "install.sh: $*" >&2
  usage
  exit 2
}
fail() {
  echo "install.sh: $*" >&2
  exit 1
}

while [ $# -gt 0 ]; do
  case "$1" in
    --target) target=${2:-}; shift 2 || bad_usage "--target needs a directory" ;;
    --robot-id) robot_id=${2:-}; shift 2 || bad_usage "--robot-id needs a value" ;;
    --profile) profile=${2:-}; shift 2 || bad_usage "--profile needs a value" ;;
    --domain) domain=${2:-}; shift 2 || bad_usage "--domain needs a value" ;;
    --backend) backend=${2:-}; shift 2 || bad_usage "--backend needs a value" ;;
    --player) player=${2:-}; shift 2 || bad_usage "--player needs a value" ;;
    --team) team=${2:-}; shift 2 || bad_usage "--team needs a value" ;;
    --build-dir) build_dir=${2:-}; shift 2 || bad_usage "--build-dir needs a directory" ;;
    --home) home=${2:-}; shift 2 || bad_usage "--home needs a path" ;;
    --libs) libs=${2:-}; shift 2 || bad_usage "--libs needs bundle or none" ;;
    --robot-glibc) robot_glibc=${2:-}; shift 2 || bad_usage "--robot-glibc needs a version" ;;
    --dry-run) dry_run=1; shift ;;
    -h | --help) usage; exit 0 ;;
    *) bad_usage "unknown argument '$1'" ;;
  esac
done

[ -n "$target" ] || bad_usage "--target: required (the robot's root, or a directory standing in for it)"
[ -d "$target" ] || bad_usage "--target: '$target' is not a directory"
target=$(cd "$target" && pwd)
[ "$target" != / ] || bad_usage "--target: refusing to install into this machine's own root"
if [ -n "$robot_id" ] && ! [[ "$robot_id" =~ ^[A-Za-z0-9][A-Za-z0-9_-]{0,63}$ ]]; then
  bad_usage "--robot-id: '$robot_id' must be letters, digits, '-' or '_' (e.g. nao-7)"
fi
if [ -n "$profile" ]; then
  case "$profile" in
    lan | loopback) [ -f "$source_dir/config/dds/$profile.xml" ] || fail "config/dds/$profile.xml is missing" ;;
    discovery-client) ;;
    *) bad_usage "--profile: '$profile' is not a profile (lan, loopback or discovery-client)" ;;
  esac
fi
[[ "$domain" =~ ^[0-9]+$ ]] && [ "$domain" -le 232 ] || bad_usage "--domain: '$domain' must be 0..232"
case "$backend" in lola | sim) ;; *) bad_usage "--backend: '$backend' must be lola or sim" ;; esac
[[ "$player" =~ ^[1-5]$ ]] || bad_usage "--player: '$player' must be 1..5"
[[ "$team" =~ ^[0-9]+$ ]] && [ "$team" -ge 1 ] && [ "$team" -le 254 ] || bad_usage "--team: '$team' must be 1..254"
case "$libs" in bundle | none) ;; *) bad_usage "--libs: '$libs' must be bundle or none" ;; esac
if [ -n "$robot_glibc" ] && ! [[ "$robot_glibc" =~ ^[0-9]+\.[0-9]+$ ]]; then
  bad_usage "--robot-glibc: '$robot_glibc' must be a version like 2.27"
fi
[[ "$home" = /* ]] || bad_usage "--home: '$home' must be an absolute path"

root_home="$target$home"
# The robot's settings: written on the first install (or when --robot-id / --profile is given).
env_file="$root_home/.config/naoloop/robot.env"
write_env=1
if [ -f "$env_file" ] && [ -z "$robot_id" ] && [ -z "$profile" ]; then
  write_env=0
elif [ -z "$robot_id" ]; then
  bad_usage "--robot-id: required for the first install (no $home/.config/naoloop/robot.env yet)"
fi

bin_dir="$build_dir/bin"
# --- checks: binaries, their libraries, glibc ---
files=()
for name in "${binaries[@]}"; do
  [ -x "$bin_dir/$name" ] || fail "$bin_dir/$name is missing: build it first (cmake --build $build_dir --target $name)"
  files+=("$bin_dir/$name")
done
for name in "${optional_binaries[@]}"; do
  [ -x "$bin_dir/$name" ] && files+=("$bin_dir/$name")
done

declare -A bundle=()
missing=()
for file in "${files[@]}"; do
  while read -r line; do
    case "$line" in
      *"=> not found"*) missing+=("${file##*/}: ${line%% *}") ;;
      *"=> /"*)
        lib=${line#*=> }
        lib=${lib%% (*}
        if ! [[ "${lib##*/}" =~ $system_libs ]]; then bundle["$lib"]=1; fi
        ;;
    esac
  done < <(ldd "$file" 2>&1)
done
if [ ${#missing[@]} -gt 0 ]; then
  printf 'install.sh: library not found: %s\n' "${missing[@]}" >&2
  fail "${#missing[@]} libraries missing (ldd); nothing installed"
fi
libs_list=()
if [ "$libs" = bundle ]; then
  for lib in "${!bundle[@]}"; do libs_list+=("$lib"); done
  if [ ${#libs_list[@]} -gt 0 ]; then
    mapfile -t libs_list < <(printf '%s\n' "${libs_list[@]}" | sort)
  fi
fi

# The newest GLIBC_ symbol version anything installed needs: the robot's glibc must be at least that.
newest_glibc=$(objdump -T "${files[@]}" "${libs_list[@]}" 2>/dev/null |
  grep -o 'GLIBC_[0-9]*\.[0-9]*' | sed 's/GLIBC_//' | sort -t. -k1,1n -k2,2n | tail -1 || true)
echo "install.sh: ${#files[@]} binaries, ${#bundle[@]} libraries beyond the C library (ldd: none missing)"
echo "install.sh: needs glibc >= ${newest_glibc:-unknown} on the robot (ldd --version there)"
if [ -n "$robot_glibc" ] && [ -n "$newest_glibc" ]; then
  if [ "$(printf '%s\n%s\n' "$robot_glibc" "$newest_glibc" | sort -t. -k1,1n -k2,2n | tail -1)" != "$robot_glibc" ]; then
    fail "the robot's glibc $robot_glibc is older than the $newest_glibc these binaries need: build for the robot (deploy/robot/README.md)"
  fi
fi

# --- install ---
run() {
  if [ "$dry_run" = 1 ]; then echo "would: $*"; else "$@"; fi
}
install_file() {  # mode source destination
  run install -D -m "$1" "$2" "$3"
}

for file in "${files[@]}"; do install_file 0755 "$file" "$root_home/naoloop/bin/${file##*/}"; done
if [ ${#libs_list[@]} -gt 0 ]; then
  echo "install.sh: bundling ${#libs_list[@]} libraries ($(du -cshL "${libs_list[@]}" | tail -1 | cut -f1)) into $home/naoloop/lib"
  run mkdir -p "$root_home/naoloop/lib"
  run install -m 0644 -t "$root_home/naoloop/lib" "${libs_list[@]}"
fi
while IFS= read -r -d '' file; do
  install_file 0644 "$file" "$root_home/naoloop/config/${file#"$source_dir/config/"}"
done < <(find "$source_dir/config" -type f -print0 | sort -z)
for unit in "$here"/units/*.service; do
  install_file 0644 "$unit" "$root_home/.config/systemd/user/${unit##*/}"
done

if [ "$write_env" = 0 ]; then
  echo "install.sh: keeping $home/.config/naoloop/robot.env"
else
  if [ -z "$profile" ]; then profile=lan; fi
  text=$(sed -e "s/@ROBOT_ID@/$robot_id/" -e "s/@PROFILE@/$profile/" -e "s/@DOMAIN@/$domain/" \
    -e "s/@BACKEND@/$backend/" -e "s/@PLAYER@/$player/" -e "s/@TEAM@/$team/" "$here/robot.env.in")
  if [ "$dry_run" = 1 ]; then
    echo "would: write $env_file (robot $robot_id, profile $profile, domain $domain)"
  else
    mkdir -p "$(dirname "$env_file")"
    printf '%s\n' "$text" > "$env_file.tmp"
    chmod 0644 "$env_file.tmp"
    mv "$env_file.tmp" "$env_file"
  fi
fi

if [ "$dry_run" = 1 ]; then
  echo "install.sh: dry run: nothing written to $target"
else
  echo "install.sh: installed into $target$home"
fi
echo "install.sh: on the robot (as nao): systemctl --user daemon-reload && systemctl --user enable --now naoloop-sensing naoloop-marker-detection naoloop-stability naoloop-team"
