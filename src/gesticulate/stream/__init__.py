"""Motion while the conversation goes on: Live Link Face packets for Unreal (MetaHuman)."""
