"""Engine adapters: one module per engine, all behind `fkref.engines.base.Engine`.

    from fkref.engines.registry import get_engine
    engine = get_engine("pinocchio")          # the adapter; imports no engine yet
    model = engine.load(robot, source)         # imports the engine; LoadFailed / Unsupported
    poses = model.fk(q)                        # {link: (B, 4, 4)}

`registry` finds the engines (entry points of the group ``fkref.engines``), `base` is
the contract every adapter implements, `tolerances` and `findings` what each engine is
held to and what it is known to get wrong, `compare` how a result is scored. This
package imports none of them: ``import fkref.engines.pinocchio`` costs Pinocchio's
adapter only.
"""
