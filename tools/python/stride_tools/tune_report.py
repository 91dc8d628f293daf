"""The study's table (CSV) and pictures (PNG): optimisation history, Pareto front, parameter
importances."""

import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import optuna  # noqa: E402

from . import common  # noqa: E402

COMPLETE = optuna.trial.TrialState.COMPLETE


def feasible(trial):
    return trial.state == COMPLETE and all(c <= 0 for c in trial.user_attrs.get("constraints",
                                                                                 [1.0]))


def pareto_front(study):
    """The feasible trials no other feasible trial beats in both speed and energy."""
    good = [t for t in study.get_trials(deepcopy=False, states=(COMPLETE,)) if feasible(t)]

    def dominated(t):
        return any(o.values[0] >= t.values[0] and o.values[1] <= t.values[1]
                   and o.values != t.values for o in good)

    return sorted((t for t in good if not dominated(t)), key=lambda t: t.values[0])


def fastest_feasible(study):
    front = pareto_front(study)
    return front[-1] if front else None


def write_table(study, path):
    frame = study.trials_dataframe()
    frame = frame.rename(columns={"values_0": "speed_m_s", "values_1": "energy"})
    frame["feasible"] = [feasible(t) for t in study.trials]
    text = frame.to_csv(index=False)
    common.write_whole(path, text)


def plot_history(study, path):
    trials = study.get_trials(deepcopy=False, states=(COMPLETE,))
    fig, (ax_speed, ax_energy) = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
    for kind, pick, style in (("feasible", feasible, "o"),
                              ("infeasible", lambda t: not feasible(t) and
                               not t.user_attrs.get("refused"), "x"),
                              ("refused by stride-gait", lambda t: t.user_attrs.get("refused"),
                               ".")):
        chosen = [t for t in trials if pick(t)]
        ax_speed.plot([t.number for t in chosen], [t.values[0] for t in chosen], style,
                      label=kind)
        ax_energy.plot([t.number for t in chosen], [t.values[1] for t in chosen], style)
    best, numbers, bests = 0.0, [], []
    for t in sorted(trials, key=lambda t: t.number):
        if feasible(t):
            best = max(best, t.values[0])
        numbers.append(t.number)
        bests.append(best)
    ax_speed.step(numbers, bests, where="post", label="fastest feasible so far")
    ax_speed.set_ylabel("speed, m/s")
    ax_energy.set_ylabel("energy")
    ax_energy.set_xlabel("trial")
    ax_speed.legend(fontsize=8)
    for ax in (ax_speed, ax_energy):
        ax.grid(alpha=0.3)
    fig.suptitle(f"{study.study_name}: optimisation history")
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def plot_pareto(study, path):
    trials = study.get_trials(deepcopy=False, states=(COMPLETE,))
    front = pareto_front(study)
    fig, ax = plt.subplots(figsize=(6, 4.5))
    other = [t for t in trials if not feasible(t) and not t.user_attrs.get("refused")]
    good = [t for t in trials if feasible(t)]
    ax.plot([t.values[0] for t in other], [t.values[1] for t in other], "x", color="0.6",
            label="infeasible (fell or torque)")
    ax.plot([t.values[0] for t in good], [t.values[1] for t in good], "o", color="C0",
            alpha=0.5, label="feasible")
    ax.plot([t.values[0] for t in front], [t.values[1] for t in front], "o-", color="C3",
            label="Pareto front")
    for t in front:
        ax.annotate(str(t.number), (t.values[0], t.values[1]), fontsize=7)
    ax.set_xlabel("speed, m/s (higher is better)")
    ax.set_ylabel("energy (lower is better)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    ax.set_title(f"{study.study_name}: speed-energy front")
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def plot_importances(study, path, seed):
    """fANOVA importances of the parameters for the speed of complete trials; None when there
    are too few trials to tell."""
    try:
        importances = optuna.importance.get_param_importances(
            study, target=lambda t: t.values[0],
            evaluator=optuna.importance.FanovaImportanceEvaluator(seed=seed))
    except (ValueError, RuntimeError, ZeroDivisionError):
        return None
    if not importances:
        return None
    names = list(importances)[::-1]
    fig, ax = plt.subplots(figsize=(6, 0.4 * len(names) + 1.5))
    ax.barh(names, [importances[n] for n in names])
    ax.set_xlabel("importance for speed (fANOVA)")
    ax.set_title(f"{study.study_name}: parameter importances")
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return path


def write(study, out_dir, seed):
    """trials.csv and the PNGs in OUT; their paths by key."""
    paths = {"trials_csv": os.path.join(out_dir, "trials.csv"),
             "history_png": os.path.join(out_dir, "history.png"),
             "pareto_png": os.path.join(out_dir, "pareto.png")}
    write_table(study, paths["trials_csv"])
    plot_history(study, paths["history_png"])
    plot_pareto(study, paths["pareto_png"])
    paths["importance_png"] = plot_importances(study, os.path.join(out_dir, "importance.png"),
                                               seed)
    paths["pareto_front"] = [{"number": t.number, "speed_m_s": round(t.values[0], 4),
                              "energy": round(t.values[1], 3)} for t in pareto_front(study)]
    return paths
