"""The inspection mission on the closure head: the route between the nozzles and the welds seen."""
