# command: study
# expect: study_unknown_key.yaml:[0-9]+:[0-9]+: error: .*override key 'interfaces.block_on_base.schme.type'
# expect: the base case has no key 'schme' in 'interfaces.block_on_base'
# expect: did you mean 'scheme'
study:
  base: ../../../cases/sliding_block/sliding_block.yaml
  variations:
    - {name: scheme, key: interfaces.block_on_base.schme.type, values: [nts, nts_stabilised]}
  metrics:
    - {name: T, peak: T}
