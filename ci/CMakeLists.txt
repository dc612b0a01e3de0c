# ci/ holds the scripts the README and .ci/run call. The installed-package
# consumer (ci/consumer/) is built by ci/consumer.sh against `cmake --install`,
# not as part of this build.
