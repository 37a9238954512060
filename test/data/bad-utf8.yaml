name: mini
sex: ÿþ
