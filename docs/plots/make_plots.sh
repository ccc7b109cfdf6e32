#!/bin/sh
# The plots in docs/stdlib.md, written here by `make plots` (or: docs/plots/make_plots.sh build/lobe).
# Each is one `lobe plot` command; the numbers are deterministic, so a rerun rewrites the same files.
set -eu
LOBE=${1:-build/lobe}
DIR=$(dirname "$0")
S=$(dirname "$0")/../../stdlib
plot() { # plot NAME ARGS...
    name=$1
    shift
    echo "lobe plot $*"
    "$LOBE" plot "$@" -o "$DIR/$name.svg"
}
plot lambert_albedo "$S/lambert.lobe" --albedo --set kd=0.8,0.5,0.2
plot blinn_phong_polar "$S/blinn_phong.lobe" --polar 30 --set kd=0.1,0.1,0.1 --set ks=0.5,0.5,0.5 --set shininess=64
plot blinn_phong_polar_log "$S/blinn_phong.lobe" --polar 30 --log --set kd=0.1,0.1,0.1 --set ks=0.5,0.5,0.5 --set shininess=64
plot ggx_polar "$S/ggx.lobe" --polar 45 --set kd=0.05,0.05,0.05 --set ks=0.9,0.6,0.3 --set alpha=0.3
plot ggx_albedo "$S/ggx.lobe" --albedo --set kd=0,0,0 --set ks=1,1,1 --set alpha=0.3
plot ggx_sphere "$S/ggx.lobe" --sphere --size 256 --set kd=0.05,0.05,0.05 --set ks=0.9,0.6,0.3 --set alpha=0.3
plot oren_nayar_polar "$S/oren_nayar.lobe" --polar 60 --cos --set sigma=1.0
plot oren_nayar_albedo "$S/oren_nayar.lobe" --albedo --set rho=1,1,1 --set sigma=1.0
