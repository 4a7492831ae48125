# OSS-Fuzz build image for visorder (projects/visorder/Dockerfile in the OSS-Fuzz repository).
# CGAL (header-only) + GMP + MPFR are the only libraries the fuzz targets need; GMP and MPFR are
# linked statically by build.sh so that the targets run on the plain OSS-Fuzz runner image.
FROM gcr.io/oss-fuzz-base/base-builder:ubuntu-24-04
RUN apt-get update && apt-get install -y --no-install-recommends \
      cmake ninja-build zip libcgal-dev libgmp-dev libmpfr-dev libboost-dev
RUN git clone --depth 1 https://github.com/visorder/visorder visorder
WORKDIR $SRC/visorder
COPY build.sh $SRC/
