"""The ride-control system ch. VII.B recommends (our extension): the LQG pitch controller on the listing-3 fin
made movable, scheduled over speed, handed out as python-control objects.  Lowest first:

* ``plant`` — the actuated plant (the fin behind its servo), its measurements, outputs and wave inputs, and
  the sea (:data:`~xr3model.ridecontrol.plant.TRIAL_SEA`, the ch. VI.C.2 trial's, the design sea);
* ``performance`` — a controller in observer form (``ControllerMatrices``) closed around the plant: the
  closed loop, the loop transfer at the fin, its margins and sensitivities, the responses per unit wave and
  the statistics in a sea;
* ``estimator`` — the sensors' noise and the wave shaping filters of the Kalman filter;
* ``design`` — the LQR weights and the LQG design at one speed;
* ``digital`` — the discrete LQG at a sample period and the sampled-data loop;
* ``schedule`` — the designs at a few speeds and the controller interpolated between them;
* ``runs`` — the digital controller with its limits closed around the non-linear and the linear model in a
  random-phase sea.
"""
