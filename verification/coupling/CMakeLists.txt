# hotbed_verification_coupling: the coupled CFD-DEM against independent values (docs/coupling.md,
# `hotbed verify --category coupling`).
hotbed_component(verification_coupling DIRS . DEPS core io sim coupling closures fixed_bed verification_common)
