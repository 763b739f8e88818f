"""Fuzzy c-means (``anfis_osl.anfis.fcm``, MATLAB's ``fcm``) against scikit-fuzzy's
``cmeans`` on three data sets with separated clusters: the same centres to 1e-4, up to the
order of the clusters (each starts from its own random partition)."""

import numpy as np
import pytest
import skfuzzy

from anfis_osl import anfis


def blobs(centres, per, spread, seed):
    rng = np.random.default_rng(seed)
    return np.vstack([c + rng.uniform(-spread, spread, size=(per, len(c))) for c in centres])


SETS = [
    (blobs([[0.0, 0.0], [5.0, 5.0], [0.0, 6.0]], 30, 0.8, 1), 3),
    (blobs([[1.0, 2.0, 3.0], [-4.0, 0.0, 1.0], [2.0, -5.0, -2.0], [6.0, 6.0, 6.0]], 25, 1.0, 2), 4),
    (blobs([[-3.0], [0.5], [4.0]], 40, 0.6, 3), 3),
]


@pytest.mark.parametrize("data,k", SETS)
def test_fcm_centres_match_scikit_fuzzy_cmeans(data, k):
    centres, u, objective = anfis.fcm(data, k)
    assert centres.shape == (k, data.shape[1]) and u.shape == (k, data.shape[0])
    np.testing.assert_allclose(u.sum(axis=0), 1.0, atol=1e-12)
    theirs = skfuzzy.cmeans(data.T, k, 2.0, error=1e-9, maxiter=1000, seed=0)[0]
    # Match each of our centres to the nearest of theirs, each used once.
    left = list(range(k))
    for c in centres:
        j = min(left, key=lambda j: np.abs(theirs[j] - c).max())
        assert np.abs(theirs[j] - c).max() <= 1e-4, (centres, theirs)
        left.remove(j)


def test_fcm_refuses_more_clusters_than_rows():
    with pytest.raises(ValueError, match="clusters"):
        anfis.fcm(np.zeros((3, 2)) + np.arange(3)[:, None], 4)
