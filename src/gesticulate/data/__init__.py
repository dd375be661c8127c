"""Corpora in the official layout: reading, writing, checking, normalisation, training windows."""
