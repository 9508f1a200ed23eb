"""conclusions.py: the conclusions carry the numbers of their inputs and say what is not determined."""
import json
import os
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
SCRIPT = os.path.join(HERE, "..", "..", "workflow", "scripts", "conclusions.py")
sys.path[:0] = [os.path.join(HERE, "..", "..", "workflow", "scripts"), os.path.join(HERE, "..", "..", "workflow")]
import conclusions  # noqa: E402


def fit(group, beta_ci, k_ci, converged=True, message=""):
    return [
        {"group": group, "model": "beverloo", "converged": converged, "message": message, "beta": sum(beta_ci) / 2 if beta_ci else None,
         "beta_ci_cov": beta_ci if converged else None, "C": 1.0, "k": 1.0, "k_ci_cov": k_ci},
        {"group": group, "model": "beverloo_fixed", "converged": True, "C": 1.61, "k": 0.93, "k_ci_cov": [0.5, 1.2]},
    ]


class Conclusions(unittest.TestCase):
    def run_script(self, bunker_count=None, determined=False, verdict_c5="untestable"):
        d = tempfile.mkdtemp()
        p = lambda n: os.path.join(d, n)  # noqa: E731
        with open(p("claims.json"), "w") as f:
            json.dump({"_criteria": {}, "C1": {"verdict": "reproduced"}, "C5": {"verdict": verdict_c5, "evidence": "EVID"},
                       "C7": {"verdict": "inconclusive"}}, f)
        with open(p("table1.csv"), "w") as f:
            f.write("model,aspect_ratio,exit_width,Q_mean,Q_err,restitution\n"
                    "granular,1.1,2.73,24.0,0.5,0.6358\ngranular,2,2.73,25.0,0.4,0.6358\n"
                    "pedestrian,1.1,2.73,25.7,0.3,0.6358\npedestrian,2,2.73,19.2,0.2,0.6358\n")
        with open(p("published.yaml"), "w") as f:
            f.write("parameters: {restitution_claimed: {normal: 0.3}}\n"
                    "table1: {granular: {aspect_1.1: 26.0, aspect_2.0: 24.0}, pedestrian: {aspect_1.1: 25.8, aspect_2.0: 19.2}}\n")
        with open(p("fig2a_fit.json"), "w") as f:
            json.dump({"fits": fit("0.5", [1.40, 1.55], [0.1, 2.0]) + fit("0", None, None, False, "refused: no dof")}, f)
        q = {"model": "granular-1.1", "series": "count", "x_min": 300, "x_max": 1800, "Q_at_max": 30.05,
             "Q_at_max_err": 0.47, "last_step": 0.128, "last_step_err": 0.029, "Q_inf": 30.3, "Q_inf_err": 0.2,
             "x_tol": 2362.0, "determined": determined, "reason": "sigma too large"}
        with open(p("bunker.json"), "w") as f:
            json.dump({"tolerance": 0.01, "count": bunker_count, "width": None, "fits": [q]}, f)
        with open(p("sens.json"), "w") as f:
            json.dump({"rows": [{"choice": "default", "orderings": {"granular-1.1 > granular-2.0": {"verdict": "unresolved"}}},
                                {"choice": "size_rule", "orderings": {"granular-1.1 > granular-2.0": {"verdict": "holds"}}},
                                {"choice": "fill", "orderings": {"granular-1.1 > granular-2.0": {"verdict": "reversed"}}}]}, f)
        with open(p("ped.json"), "w") as f:
            json.dump({"main": "2", "pooled": {"slope": 2.37, "slope_ci": [2.29, 2.44], "beta": 1.08},
                       "points": [{"source": "pedexp", "D": 1.44, "QD": 1.65, "QD_err": 0.7, "status": "within"},
                                  {"source": "pedexp", "D": 2.88, "QD": 8.04, "QD_err": 0.33, "status": "above"}]}, f)
        with open(p("ts.json"), "w") as f:
            json.dump({"experiments": {"fig2a": {"0": {"steps_per_tc": 70.0, "rule": "not established", "needed_window_s": 18906.0},
                                                 "0.5": {"steps_per_tc": 25.0, "rule": "equivalent"}}}}, f)
        out = p("c.tex")
        subprocess.run([sys.executable, SCRIPT, "--claims", p("claims.json"), "--table1", p("table1.csv"),
                        "--published", p("published.yaml"), "--fits", p("fig2a_fit.json"), "--bunker", p("bunker.json"),
                        "--sensitivity", p("sens.json"), "--pedflow", p("ped.json"), "--timestep", p("ts.json"), "--profile", "test", "--out", out],
                       check=True, cwd=os.path.join(HERE, "..", "..", "workflow", "scripts"))
        with open(out) as f:
            return f.read()

    def test_numbers_of_the_inputs_appear(self):
        t = self.run_script()
        self.assertIn("restitution of 0.64", t)
        self.assertIn("not the 0.3", t)
        self.assertIn("$24.00 \\pm 0.50$ against 26.00 (-7.7\\,\\%)", t)
        self.assertIn("2 of 4 within two standard errors", t)  # granular 1.1 is 4 errors low, 2.0 2.5 high
        self.assertIn("\\emph{untestable}: EVID", t)
        self.assertIn("$1.48$ [1.40, 1.55]", t)
        self.assertIn("1 of 1 fitted intervals are narrower than 0.2", t)
        self.assertIn("not fitted (refused: no dof)", t)
        self.assertIn("only size\\_rule produces", t)
        self.assertIn("fill reverses it", t)
        self.assertIn("$+12.8 \\pm 2.9$", t)
        self.assertIn("of 2 model points 1 lie above", t)
        self.assertIn("inconclusive: C7", t)
        self.assertNotIn("_criteria", t)
        self.assertIn("of 2 experiment series, 1 at 25 steps per $t_c$ (equivalent); 1 at 70 steps per $t_c$ "
                      "(not established; the study would need 18906--18906~s", t)

    def test_undetermined_and_determined_limits_are_told_apart(self):
        self.assertIn("the deep limit is not determined (sigma too large)", self.run_script())
        self.assertIn("No deeper default could be chosen", self.run_script())
        t = self.run_script(bunker_count=2400, determined=True)
        self.assertIn("within 1\\,\\% from about 2362 particles", t)
        self.assertIn("proposes 2400 particles", t)


if __name__ == "__main__":
    unittest.main()


class Undecided(unittest.TestCase):
    def test_an_undecided_claim_says_what_deciding_it_takes(self):
        pr = {"status": "needs more runs", "factor": 2352.5, "core_hours_needed": 594.0, "affordable": False}
        self.assertEqual(conclusions.undecided("C2", {"precision": pr}),
                         "C2 needs 2352$\\times$ this profile's runs (594 core-hours, beyond the budget a claim).")
        self.assertIn("more runs would not decide it", conclusions.undecided("C1", {"precision": {"status": "misfit-bound"}}))
        self.assertIn("near the criterion", conclusions.undecided("C7", {"precision": {"status": "reached"}}))
