# The paper's run: dense sample, dry (base-dense.yaml as it is).
base: base-dense.yaml
