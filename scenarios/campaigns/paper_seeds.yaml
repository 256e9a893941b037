# The paper's scenario under every method, over 50 seeds of the channel.
# Results: docs/results.md; how to run: docs/campaigns.md.
name: paper_seeds
description: paper.yaml, 50 seeds, every method.
scenario: ../paper.yaml
methods: [predicted, worst-case, zero-delay, latest, cacc, cacc-ideal, cacc-oracle, ploeg, ploeg-ideal]
seeds: {first: 1, count: 50}
