"""The ride-control system ch. VII.B recommends (our extension): the LQG pitch controller on the listing-3 fin
made movable, scheduled over speed, handed out as python-control objects.  Lowest first:

* ``plant`` — the actuated plant (the fin behind its servo), its measurements (the optional bow probe's
  too), outputs and wave inputs, and the sea (:data:`~xr3model.ridecontrol.plant.TRIAL_SEA`, the ch. VI.C.2
  trial's, the design sea);
* ``wave_model`` — the one coherent wave of the Kalman filter: the spectral factor of every wave input,
  fitted by vector fitting with common poles;
* ``performance`` — a controller in observer form (``ControllerMatrices``) closed around the plant: the
  closed loop, the loop transfer at the fin, its margins (from the frequency response) and sensitivities, the
  responses per unit wave and the statistics in a sea;
* ``estimator`` — the sensors and their noise;
* ``design`` — the LQR weights and the LQG design at one speed;
* ``digital`` — the discrete LQG at a sample period, the sampled-data loop, its margins and its variances;
* ``schedule`` — the designs at a table of speeds and the nearest one looked up;
* ``runs`` — the digital controller with its limits closed around the non-linear and the linear model in a
  random-phase sea.
"""
