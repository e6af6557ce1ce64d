"""The contract between the harness and the domains: a domain's declaration as data
(`domain.DomainSpec`), the registry that names domains (`registry`), the result columns a domain adds
(`columns`), and located reading of YAML (`reader`, `names`). It imports nothing above it: nothing of
`tampbench.domains`, the config, the results or the execution."""
