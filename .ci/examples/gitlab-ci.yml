# GitLab CI: the conformance run over 4 parallel jobs, joined by a fifth (docs/ci.md).
# The image is Debian 12; scripts/install-deps.sh installs what the project needs.
image: debian:bookworm

stages: [build, shard, merge]

build:
  stage: build
  script:
    - bash scripts/install-deps.sh
    - cmake --preset default
    - cmake --build --preset default --parallel "$(nproc)"
  artifacts:
    paths: [build/apps/shadecheck/shadecheck]
    expire_in: 1 day

shard:
  stage: shard
  parallel: 4
  script:
    - bash scripts/install-deps.sh
    # CI_NODE_INDEX is 1..CI_NODE_TOTAL: the shard --fraction-start takes.
    - bash scripts/ci-shard.sh run "$CI_NODE_INDEX" "$CI_NODE_TOTAL" "shard-$CI_NODE_INDEX"
        --backends all --jobs "$(nproc)" --no-cache
  artifacts:
    when: always
    paths: ["shard-$CI_NODE_INDEX/"]
    expire_in: 1 day

merge:
  stage: merge
  needs: [shard]
  script:
    - bash scripts/install-deps.sh
    - bash scripts/ci-shard.sh merge report shard-*
  artifacts:
    when: always
    paths: [report/]
    reports:
      junit: report/junit.xml
