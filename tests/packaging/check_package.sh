#!/usr/bin/env bash
# check_package.sh BUILD_DIR OUT_DIR SOURCE_DIR: build the DEB and check its contents.
set -euo pipefail
build=$1 out=$2 source=$3
rm -rf "$out" && mkdir -p "$out"
fail() { echo "FAIL: $*" >&2; exit 1; }

desktop-file-validate "$source/packaging/plasticfit.desktop" || fail "desktop entry is invalid"
appstreamcli validate --no-net --pedantic "$source/packaging/org.plasticfit.PlasticFit.metainfo.xml" \
  || fail "AppStream metadata is invalid"

cpack --config "$build/CPackConfig.cmake" -G DEB -B "$out" > "$out/cpack.log" 2>&1 \
  || { cat "$out/cpack.log"; fail "cpack -G DEB failed"; }
deb=$(ls "$out"/*.deb 2>/dev/null | head -n 1)
[[ -n "$deb" ]] || fail "no .deb produced in $out"

contents=$(dpkg-deb -c "$deb")
for path in ./usr/bin/plasticfit ./usr/bin/plasticfit-cli \
    ./usr/share/applications/plasticfit.desktop \
    ./usr/share/metainfo/org.plasticfit.PlasticFit.metainfo.xml \
    ./usr/share/icons/hicolor/scalable/apps/plasticfit.svg \
    ./usr/share/plasticfit/demo/scan.nii.gz ./usr/share/plasticfit/demo/brain_template.obj \
    ./usr/share/plasticfit/demo/NOTICE.md ./usr/share/plasticfit/workflow/Snakefile \
    ./usr/share/plasticfit/workflow/cohort.py \
    ./usr/share/plasticfit/workflow/profiles/slurm/config.yaml \
    ./usr/share/plasticfit/workflow/profiles/slurm/status.py; do
  grep -q " $path\$" <<<"$contents" || fail "$deb lacks $path"
done

depends=$(dpkg-deb -f "$deb" Depends)
for lib in libqt5widgets5 libinsighttoolkit5 libvtk9; do
  grep -q "$lib" <<<"$depends" || fail "$deb does not depend on $lib (Depends: $depends)"
done
[[ $(dpkg-deb -f "$deb" Package) == plasticfit ]] || fail "package name is not plasticfit"

# The packaged CLI runs from an unpacked tree.
root="$out/root"
dpkg-deb -x "$deb" "$root"
"$root/usr/bin/plasticfit-cli" --version | grep -q plasticfit-cli || fail "packaged CLI does not run"
echo "package ok: $deb"
