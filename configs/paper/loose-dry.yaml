# The paper's run: loose sample, dry (base-loose.yaml as it is).
base: base-loose.yaml
