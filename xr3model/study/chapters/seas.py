"""Settings of an irregular sea, shared by the irregular-sea chapters."""

from __future__ import annotations

from dataclasses import dataclass

from xr3model.ridecontrol.plant import TRIAL_SEA
from xr3model.sea import spectra
from xr3model.study.settings import StudySettings, setting


@dataclass(frozen=True)
class SeaSettings(StudySettings):
    """A sea of a spectrum of ``spectra.SPECTRA`` with H_s, T_p and (JONSWAP) γ; checked against the
    spectrum's validity (``spectra.check_sea``).  The defaults are the ch. VI.C.2 trial's sea,
    ``ridecontrol.plant.TRIAL_SEA``."""

    spectrum: str = setting(TRIAL_SEA.spectrum, "", "wave spectrum", choices=spectra.SPECTRA)
    hs_ft: float = setting(TRIAL_SEA.hs_ft, "ft", "significant wave height H_s (ch. VI.C.2: waves of 3 to 6 in)",
                           lo=0.0, hi=30.0, lo_open=True)
    tp_s: float = setting(TRIAL_SEA.tp_s, "s", "spectral peak period T_p (2 pi / 2.2 rad/s, ch. VI.C.2)", lo=0.0,
                          hi=30.0, lo_open=True)
    jonswap_gamma: float = setting(TRIAL_SEA.gamma, "1", "JONSWAP peak enhancement factor gamma (ignored by ittc; "
                                   "DNV-RP-C205 3.5.5.5 gives the trial sea 1: its Tp/sqrt(Hs) is 8.45 s/m^0.5, above 5)",
                                   lo=1.0, hi=7.0)
    seed: int = setting(1977, "1", "seed of the random phases of the simulated seas", lo=0, hi=2**63 - 1,
                        integer=True)

    def check(self):
        spectra.check_sea(self.spectrum, self.hs_ft, self.tp_s, self.jonswap_gamma)

    def wave_spectrum(self, omega, hs_ft=None, tp_s=None):
        return spectra.spectrum(self.spectrum, omega, self.hs_ft if hs_ft is None else hs_ft,
                                self.tp_s if tp_s is None else tp_s, self.jonswap_gamma)
