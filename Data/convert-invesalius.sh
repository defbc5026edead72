#!/usr/bin/env bash
# Convert Debian's InVesalius example head CT (package invesalius-examples, GPL-2) into a
# MetaImage pair that vtkMetaImageReader reads: <outdir>/cranium.mhd + <outdir>/matrix.dat.
#
# Usage: Data/convert-invesalius.sh [--force] [outdir]
#   outdir   where to write (default: <repo>/build/Data/cranium)
#   --force  convert again even when outdir already holds a complete conversion
#
# The .inv3 file is a gzip-compressed tar. Its main.plist describes matrix.dat: raw int16
# Hounsfield units, shape (z, y, x), spacing (x, y, z) in mm. Shape, spacing, dtype and file
# name are read from main.plist; the size of matrix.dat is checked against the shape.
# Idempotent: a complete earlier conversion is left as it is.
set -euo pipefail

# RAYMARCH_CRANIUM_INV3 overrides the archive (for tests of this script).
readonly INV3="${RAYMARCH_CRANIUM_INV3:-/usr/share/doc/invesalius-examples/examples/Cranium.inv3}"
readonly PACKAGE="invesalius-examples"

script_dir="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
repo_dir="$(cd "${script_dir}/.." && pwd)"

die()
{
  echo "convert-invesalius: error: $*" >&2
  exit 1
}

usage()
{
  sed -n '5,7p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'
}

force=0
outdir=""
while [[ $# -gt 0 ]]; do
  case "$1" in
    -h | --help)
      usage
      exit 0
      ;;
    --force)
      force=1
      ;;
    -*)
      echo "convert-invesalius: error: unknown option '$1'" >&2
      usage >&2
      exit 2
      ;;
    *)
      [[ -z "${outdir}" ]] || {
        echo "convert-invesalius: error: more than one output folder given" >&2
        exit 2
      }
      outdir="$1"
      ;;
  esac
  shift
done
outdir="${outdir:-${repo_dir}/build/Data/cranium}"

readonly MHD_NAME="cranium.mhd"
readonly RAW_NAME="matrix.dat"

# Size in bytes that the .mhd header in $1 promises for its raw file (MET_SHORT only), or
# nothing when the header cannot be read.
expected_raw_size()
{
  awk -F '=' '
    $1 ~ /^[ \t]*DimSize[ \t]*$/ { n = split($2, d, " "); p = 1; for (i = 1; i <= n; i++) p *= d[i] }
    $1 ~ /^[ \t]*ElementType[ \t]*$/ { gsub(/[ \t]/, "", $2); t = $2 }
    END { if (p > 0 && t == "MET_SHORT") printf "%d\n", p * 2 }
  ' "$1" 2>/dev/null || true
}

file_size()
{
  stat -c %s "$1"
}

# 1. Already done?
if [[ ${force} -eq 0 && -f "${outdir}/${MHD_NAME}" && -f "${outdir}/${RAW_NAME}" ]]; then
  want="$(expected_raw_size "${outdir}/${MHD_NAME}")"
  if [[ -n "${want}" && "$(file_size "${outdir}/${RAW_NAME}")" == "${want}" ]]; then
    echo "convert-invesalius: already converted: ${outdir}/${MHD_NAME}"
    exit 0
  fi
  echo "convert-invesalius: ${outdir} holds an incomplete conversion; converting again"
fi

# 2. Inputs and tools.
if [[ ! -f "${INV3}" ]]; then
  die "${INV3} not found: install the Debian package '${PACKAGE}'" \
    "(sudo apt-get install ${PACKAGE}, or run ./setup.sh)"
fi
[[ -r "${INV3}" ]] || die "${INV3} is not readable"
for tool in tar gzip awk stat; do
  command -v "${tool}" >/dev/null 2>&1 || die "'${tool}' is needed but not installed"
done
python="$(command -v python3 || true)"
[[ -n "${python}" ]] || die "python3 is needed to read main.plist (sudo apt-get install python3)"

mkdir -p "${outdir}" || die "cannot create the output folder ${outdir}"
[[ -w "${outdir}" ]] || die "the output folder ${outdir} is not writable"

work="$(mktemp -d "${outdir}/.convert.XXXXXX")" || die "cannot create a temporary folder in ${outdir}"
trap 'rm -rf "${work}"' EXIT

# 3. Extract main.plist, then read the description of the matrix from it.
tar -xzf "${INV3}" -C "${work}" --no-same-owner --no-same-permissions --wildcards --no-anchored 'main.plist' \
  || die "cannot extract main.plist from ${INV3} (is the file damaged? reinstall ${PACKAGE})"
plist="$(find "${work}" -name main.plist -type f | head -n 1)"
[[ -n "${plist}" ]] || die "no main.plist inside ${INV3}"

# Prints: <filename> <nx> <ny> <nz> <sx> <sy> <sz> <min> <max> (min/max: the plist's
# scalar_range, or '-' when absent).
desc="$("${python}" - "${plist}" <<'EOF'
import plistlib, sys
try:
    with open(sys.argv[1], "rb") as f:
        p = plistlib.load(f)
    m = p["matrix"]
    if m.get("dtype") != "int16":
        sys.exit("matrix dtype is %r, only int16 is supported" % m.get("dtype"))
    shape = [int(v) for v in m["shape"]]         # (z, y, x)
    spacing = [float(v) for v in p["spacing"]]   # (x, y, z)
    if len(shape) != 3 or min(shape) <= 0:
        sys.exit("bad matrix shape %r" % (shape,))
    if len(spacing) != 3 or min(spacing) <= 0:
        sys.exit("bad spacing %r" % (spacing,))
    name = str(m["filename"])
    if "/" in name or not name or any(c.isspace() for c in name):
        sys.exit("unexpected matrix file name %r" % name)
    r = p.get("scalar_range")
    lo, hi = ("%d" % r[0], "%d" % r[1]) if r and len(r) == 2 else ("-", "-")
    print(name, shape[2], shape[1], shape[0],
          "%.6g" % spacing[0], "%.6g" % spacing[1], "%.6g" % spacing[2], lo, hi)
except KeyError as e:
    sys.exit("main.plist lacks the key %s" % e)
except Exception as e:
    sys.exit("cannot read main.plist: %s" % e)
EOF
)" || die "main.plist of ${INV3}: unexpected content (see above)"
read -r raw_in nx ny nz sx sy sz range_lo range_hi <<<"${desc}"

# 4. Extract the matrix and check its size against the shape.
tar -xzf "${INV3}" -C "${work}" --no-same-owner --no-same-permissions --wildcards --no-anchored "${raw_in}" \
  || die "cannot extract ${raw_in} from ${INV3}"
raw="$(find "${work}" -name "${raw_in}" -type f | head -n 1)"
[[ -n "${raw}" ]] || die "no ${raw_in} inside ${INV3}"
want=$((nx * ny * nz * 2))
have="$(file_size "${raw}")"
[[ "${have}" == "${want}" ]] \
  || die "${raw_in} has ${have} bytes, main.plist promises ${nx}x${ny}x${nz} int16 = ${want}"

# 5. Sanity check of the byte order: little-endian Hounsfield units lie inside the plist's
# scalar_range (a byte-swapped file would not).
"${python}" - "${raw}" "${range_lo}" "${range_hi}" <<'EOF' || die "${raw_in}: values do not look like little-endian Hounsfield units"
import array, sys
a = array.array("h")
with open(sys.argv[1], "rb") as f:
    a.frombytes(f.read())
if sys.byteorder == "big":
    a.byteswap()
lo, hi = min(a), max(a)
if sys.argv[2] != "-":
    if lo < int(sys.argv[2]) or hi > int(sys.argv[3]):
        sys.exit("range %d..%d outside main.plist's %s..%s" % (lo, hi, sys.argv[2], sys.argv[3]))
elif lo < -4096 or hi > 16384:
    sys.exit("range %d..%d is not a CT range" % (lo, hi))
EOF

# 6. Write the header, then move both into place (the header last: it marks completion).
cat >"${work}/${MHD_NAME}" <<EOF
ObjectType = Image
NDims = 3
BinaryData = True
BinaryDataByteOrderMSB = False
CompressedData = False
Offset = 0 0 0
ElementSpacing = ${sx} ${sy} ${sz}
DimSize = ${nx} ${ny} ${nz}
ElementNumberOfChannels = 1
ElementType = MET_SHORT
ElementDataFile = ${RAW_NAME}
EOF

chmod 0644 "${raw}" "${work}/${MHD_NAME}"
rm -f "${outdir}/${MHD_NAME}"
mv -f "${raw}" "${outdir}/${RAW_NAME}" || die "cannot write ${outdir}/${RAW_NAME}"
mv -f "${work}/${MHD_NAME}" "${outdir}/${MHD_NAME}" || die "cannot write ${outdir}/${MHD_NAME}"

echo "convert-invesalius: wrote ${outdir}/${MHD_NAME} (${nx}x${ny}x${nz} int16 HU," \
  "spacing ${sx} ${sy} ${sz} mm)"
