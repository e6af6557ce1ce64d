"""Result records, experiment metadata and the results folder."""
