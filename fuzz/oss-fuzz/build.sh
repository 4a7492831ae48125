#!/bin/bash -eu
# OSS-Fuzz build script (projects/visorder/build.sh in the OSS-Fuzz repository; the copy that
# matters lives in the visorder tree at fuzz/oss-fuzz/build.sh). Builds the fuzz targets of
# fuzz/targets with OSS-Fuzz's $CC, $CXX, $CFLAGS, $CXXFLAGS and $LIB_FUZZING_ENGINE and puts
# into $OUT each target, its seed corpus (<target>_seed_corpus.zip), dictionary (<target>.dict)
# and options (<target>.options). The sanitizers come from $CFLAGS/$CXXFLAGS alone
# (VISORDER_LIBFUZZER stays OFF), and the build type "OssFuzz" adds no optimization flags of
# its own.
cd "$SRC/visorder"
libdir=/usr/lib/x86_64-linux-gnu
cmake -S . -B build-oss-fuzz -G Ninja \
  -DCMAKE_C_COMPILER="$CC" -DCMAKE_CXX_COMPILER="$CXX" \
  -DCMAKE_C_FLAGS="$CFLAGS" -DCMAKE_CXX_FLAGS="$CXXFLAGS" \
  -DCMAKE_BUILD_TYPE=OssFuzz \
  -DVISORDER_FUZZ_ENGINE="$LIB_FUZZING_ENGINE" -DVISORDER_LIBFUZZER=OFF \
  -DVISORDER_WERROR=OFF -DVISORDER_BUILD_TESTS=OFF -DVISORDER_BUILD_BENCH=OFF \
  -DVISORDER_BUILD_APPS=OFF -DVISORDER_WITH_EMBREE=OFF -DVISORDER_WITH_TETGEN=OFF \
  -DVISORDER_WITH_OPENMESH=OFF -DVISORDER_WITH_PNG=OFF \
  -DVISORDER_GMP="$libdir/libgmp.a" -DVISORDER_MPFR="$libdir/libmpfr.a"
ninja -C build-oss-fuzz visorder_fuzzers

for target in fuzz_vtk fuzz_ucd fuzz_tetgen fuzz_mesh_sort; do
  cp "build-oss-fuzz/fuzz/targets/$target" "$OUT/"
  (cd "fuzz/corpus/$target" && zip -q -j "$OUT/${target}_seed_corpus.zip" ./*)
  if [ -f "fuzz/corpus/$target.dict" ]; then
    cp "fuzz/corpus/$target.dict" "$OUT/"
  fi
  cp "fuzz/oss-fuzz/$target.options" "$OUT/"
done
