"""The ride-control system ch. VII recommends: plant, estimator, LQG design, the sampled-data loop and its schedule, closed-loop runs."""
