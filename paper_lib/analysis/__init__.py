"""What the project does with fitted models: the paper's claims (:mod:`.claims`), the data
sets and cached fits of the replication (:mod:`.study`), and, beyond the paper, synthesis,
sensitivity, generalisation and a peer model. Imports the method layer, never the
presentation."""
