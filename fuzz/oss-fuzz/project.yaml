# OSS-Fuzz project file (projects/visorder/project.yaml in the OSS-Fuzz repository), with the
# Dockerfile and build.sh beside it; docs/fuzzing.md says how they are used. main_repo and
# primary_contact are to be set to the project's public repository and maintainer.
homepage: "https://github.com/visorder/visorder"
main_repo: "https://github.com/visorder/visorder"
primary_contact: "visorder-maintainers@example.org"
language: c++
base_os_version: ubuntu-24-04
architectures:
  - x86_64
fuzzing_engines:
  - libfuzzer
  - afl
  - honggfuzz
# MemorySanitizer needs every linked library instrumented; GMP (CGAL's exact fallbacks) is not.
sanitizers:
  - address
  - undefined
