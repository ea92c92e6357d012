"""Controllers: gait phase machines and the remote-control command stream."""
