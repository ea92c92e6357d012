"""What combines a simulation with a controller: rollouts, batches of them, the environment."""
