#!/usr/bin/env bash
# Installs the build into a scratch prefix, then builds and runs the
# external project against it twice: with find_package from the install and
# from the build tree; and compiles the same program with pkg-config.
set -euo pipefail
src=$1
build=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/prefix" >/dev/null
cmake -S "$src/tests/external" -B "$work/from-install" -DCMAKE_PREFIX_PATH="$work/prefix" >/dev/null
cmake --build "$work/from-install" >/dev/null
"$work/from-install/external_user"
cmake -S "$src/tests/external" -B "$work/from-build" -Dundertow_DIR="$build/cmake/build-tree" >/dev/null
cmake --build "$work/from-build" >/dev/null
"$work/from-build/external_user"
export PKG_CONFIG_PATH="$work/prefix/lib/pkgconfig"
sed -i "s|^prefix=.*|prefix=$work/prefix|" "$work/prefix/lib/pkgconfig/undertow.pc"
cc -std=c99 -DUNDERTOW_PLUGIN_DIR_FROM_PACKAGE="\"$(pkg-config --variable=plugindir undertow)\"" \
  "$src/tests/external/main.c" $(pkg-config --cflags --libs undertow) -Wl,-rpath,"$work/prefix/lib" -o "$work/pc_user"
"$work/pc_user"
echo "external project: built and ran against the install, the build tree and pkg-config"
