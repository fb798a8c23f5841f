"""lasmp.gcfreeze.frozen_imports: the collector paused in the block, everything alive then frozen, the collector
as it was afterwards (also when the block raises)."""

import gc

import pytest

from lasmp.gcfreeze import frozen_imports


@pytest.fixture(autouse=True)
def _unfreeze():
    """Give the frozen objects back to the collector after each test (gc.freeze is process-wide)."""
    yield
    gc.unfreeze()
    gc.enable()


def test_the_block_runs_with_the_collector_paused_and_what_it_made_is_frozen():
    gc.unfreeze()
    assert gc.isenabled() and gc.get_freeze_count() == 0
    with frozen_imports():
        assert not gc.isenabled()
        made = [[i] for i in range(1000)]  # tracked objects, alive after the block (as imported modules are)
    assert gc.isenabled()
    assert gc.get_freeze_count() >= len(made)  # in the permanent generation: full collections skip them
    assert not any(made[0] is o for o in gc.get_objects())  # (get_objects lists the collected generations only)


def test_the_collector_is_on_again_after_a_failed_block_and_stays_off_if_it_was():
    with pytest.raises(ImportError):
        with frozen_imports():
            raise ImportError("no module named 'x'")
    assert gc.isenabled()
    gc.disable()
    with frozen_imports():
        pass
    assert not gc.isenabled()
