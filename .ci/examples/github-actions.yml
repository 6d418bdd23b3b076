# GitHub Actions: the conformance run over 4 parallel jobs, joined by a fifth (docs/ci.md).
# Copy to .github/workflows/conformance.yml.
name: conformance
on: [push, pull_request]
jobs:
  shard:
    runs-on: ubuntu-latest
    container: debian:bookworm
    strategy:
      fail-fast: false
      matrix:
        shard: [1, 2, 3, 4]
    steps:
      - uses: actions/checkout@v4
      - run: bash scripts/install-deps.sh
      - run: cmake --preset default && cmake --build --preset default --parallel "$(nproc)"
      - run: >
          bash scripts/ci-shard.sh run ${{ matrix.shard }} 4 shard-${{ matrix.shard }}
          --backends all --jobs "$(nproc)" --no-cache
      - uses: actions/upload-artifact@v4
        if: always()
        with:
          name: shard-${{ matrix.shard }}
          path: shard-${{ matrix.shard }}/
  merge:
    needs: shard
    if: always()
    runs-on: ubuntu-latest
    container: debian:bookworm
    steps:
      - uses: actions/checkout@v4
      - run: bash scripts/install-deps.sh
      - run: cmake --preset default && cmake --build --preset default --target shadecheck
      - uses: actions/download-artifact@v4
        with:
          pattern: shard-*
      - run: bash scripts/ci-shard.sh merge report shard-*
      - uses: actions/upload-artifact@v4
        if: always()
        with:
          name: report
          path: report/
