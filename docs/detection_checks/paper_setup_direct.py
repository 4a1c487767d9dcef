"""Paper setup, the default cooperative estimator (direct), cfar (pfa 1e-3) against known K = 4.

Per SNR_r: Pd per target (GOSPA hits at c = 2 m), false estimates per frame, MSE over the hits
with cfar against the MSE with known K. Usage: ``python paper_setup_direct.py TRIALS [SEED]``.
"""
import sys

import numpy as np

from harness.localize.direct import direct_estimate
from harness.metrics import gospa, match_to_truth
from harness.paper import PaperSetup, paper_codes, simulate_trials

S = PaperSetup()
truth = np.asarray(S.targets, float)
trials = int(sys.argv[1])
seed = int(sys.argv[2]) if len(sys.argv) > 2 else 0
print("snr_r_db,trials,pd_t1,pd_t2,pd_t3,pd_t4,false_per_frame,false_frames,mse_cfar_m2,mse_known_m2,ratio")
for snr in (10.0, 20.0, 30.0):
    codes = paper_codes(7)
    rng = np.random.default_rng([seed, int(snr) + 70])
    tr = simulate_trials(S, snr, trials, rng, codes)
    kw = dict(bandwidth_hz=S.waveform.bandwidth_hz, radar_xy=S.radar_xy, coop_xy=np.asarray([S.coop_xy], float),
              broadside_rad=S.broadside_rad)
    ys, cs = [tr.y_mono, tr.y_bi], [codes[0], codes[1]]
    cf = direct_estimate(ys, cs, detection="cfar", pfa=1e-3, **kw)
    kn = direct_estimate(ys, cs, num_targets=4, **kw)
    T = np.broadcast_to(truth, (trials, 4, 2))
    g = gospa(cf.xy_m, T, c=2.0)
    pd = (g.index >= 0).mean(0)
    _, sq = match_to_truth(kn.xy_m, T)
    mse_c, mse_k = np.nanmean(g.dist_m**2), np.nanmean(sq)
    print(f"{snr:g},{trials},{pd[0]:.4f},{pd[1]:.4f},{pd[2]:.4f},{pd[3]:.4f},{g.false.mean():.2e},"
          f"{int((g.false > 0).sum())},{mse_c:.4g},{mse_k:.4g},{mse_c / mse_k:.3f}", flush=True)
