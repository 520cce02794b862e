"""Presentation from datasets only: the report helpers of the chapters and the figures' plotting."""
